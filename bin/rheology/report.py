"""The seed study's results page: doc/results.md from doc/results/results.json (issue 10).

``build(sweep_dir, doc_dir)`` turns the output of tutorials/sweeps/viscousInertial (cases/,
cases_check/) into doc_dir/results/: the sweep table, fits and figures of ``collect``, the
seed's Fig. 5 (P and phi against strain at three St), Fig. 3 (force networks through ParaView),
the resolution and size check, the cost of every point, and one results.json with everything
the page quotes. ``write_page(results_json, page)`` then renders doc/results.md from that JSON
alone: every number on the page is read from the committed JSON, none is typed in. The seed's
own values (SEED, below) are the paper's, quoted with the place they come from.
"""
import glob
import json
import math
import os
import re

import numpy as np

from . import fits as F
from . import io, table

# The seed paper (Konidena et al., ../shared/seeds/000_efc64574258801a7.txt): Table I and the
# numbers of its text. alpha_phi is imposed there (0.1); alpha_mu is the best collapse.
SEED = {
    "tableI": [
        {"mu_f": 0.15, "phi_c": 0.60, "phi_c_se": 0.02, "a_phi": 0.62, "alpha_phi": 0.1,
         "mu_c": 0.30, "mu_c_se": 0.02, "a_mu": 14.3, "alpha_mu": 0.029},
        {"mu_f": 0.5, "phi_c": 0.58, "phi_c_se": 0.01, "a_phi": 0.75, "alpha_phi": 0.1,
         "mu_c": 0.30, "mu_c_se": 0.05, "a_mu": 20.7, "alpha_mu": 0.0156},
        {"mu_f": 0.8, "phi_c": 0.55, "phi_c_se": 0.05, "a_phi": 0.82, "alpha_phi": 0.1,
         "mu_c": 0.30, "mu_c_se": 0.08, "a_mu": 26.5, "alpha_mu": 0.00875},
    ],
    "St_mu": {"0.15": 35, "0.5": 64, "0.8": 114},          # text below Table I
    "cell": {"Lx_d": 10, "Ly_d": 10.6, "Lz_d": 10, "cells": [200, 212, 200], "d_over_h": 20,
             "mobile": 773, "plate": 98},
}
# seed Fig. 5: St 0.0125, 20 and 120, "one at each extreme of the viscous and inertial regimes
# and an intermediate value": (eta_f / water, St) of the matrix (St 20 is also an edge point at
# 100 x water; the matrix's own St 20 point is at 10 x water)
FIG5_POINTS = ((1000, 0.0125), (10, 20), (10, 120))
FIG3_POINTS = ((1000, 0.65), (10, 206.5))  # seed Fig. 3: K = 0.065 at eta_f 1000 and 10 x water
REFERENCE_FRICTION = 0.15
WATER = 1e-3


# ----------------------------------------------------------------------------- cost
def case_cost(casedir):
    """Wall seconds of the solver in a case (all its runs: log.suspensionFoam and the logs
    of earlier runs kept as .previous), the largest overlap / d of the runs, its cell count
    (log.blockMesh) and ranks."""
    seconds, overlap = 0.0, math.nan
    for log in glob.glob(os.path.join(casedir, "log.suspensionFoam*")):
        last = lastOverlap = None
        with open(log, errors="replace") as f:
            for line in f:
                if line.startswith("ExecutionTime"):
                    last = line
                elif "largest overlap/d" in line:
                    lastOverlap = line
        m = re.search(r"ClockTime = ([0-9.eE+-]+)", last or "")
        seconds += float(m.group(1)) if m else 0.0
        # 'particleSuspension: largest overlap/d X (run: Y)': Y, the largest of the run
        m = re.search(r"\(run: ([0-9.eE+-]+)\)", lastOverlap or "")
        if m:
            overlap = float(m.group(1)) if math.isnan(overlap) else max(overlap, float(m.group(1)))
    cells = math.nan
    try:
        with open(os.path.join(casedir, "log.blockMesh"), errors="replace") as f:
            m = re.search(r"nCells: (\d+)", f.read())
            cells = int(m.group(1)) if m else math.nan
    except OSError:
        pass
    ranks = len(glob.glob(os.path.join(casedir, "processor*"))) or 1
    return {"wallSeconds": seconds, "maxOverlapOverD": overlap, "cells": cells, "ranks": ranks}


def _near(a, b, rel=1e-3):
    return abs(a - b) <= rel * max(abs(a), abs(b))


def _find(summaries, eta_ratio, st, mu_f=REFERENCE_FRICTION):
    """The sweep's case at (eta_f / water, St, mu_f), or None."""
    for s in summaries:
        if (_near(s.mean("St"), st) and _near(s.parameters["eta_f"] / WATER, eta_ratio)
                and _near(s.parameters["mu_f"], mu_f)):
            return s
    return None


def _case_key(s):
    p = s.parameters
    return {"case": s.case, "etaRatio": p["eta_f"] / WATER, "St": s.mean("St"),
            "K_phi": s.mean("K_phi"), "mu_f": p["mu_f"]}


# ----------------------------------------------------------------------------- Fig. 5
def fig5(summaries, outdir):
    """Seed Fig. 5: P_bottom/mean and phi/mean over the steady window at the seed's three St
    (mu_f 0.15). Returns {points: [{case, St, strain window, relative rms of P and phi}], png}."""
    from . import plots
    series = []
    for eta_ratio, st in FIG5_POINTS:
        s = _find(summaries, eta_ratio, st)
        if s is None:
            continue
        ser = io.load_rheology_dat(s.casedir, s.parameters.get("gammaDot"))
        w = (ser["strain"] >= s.window["strainStart"]) & (ser["strain"] <= s.window["strainEnd"])
        x, P, phi = ser["strain"][w], ser["P_bottom"][w], ser["phi"][w]
        series.append({"case": s.case, "St": st, "etaRatio": s.parameters["eta_f"] / WATER,
                       "strainStart": float(x[0]), "strainEnd": float(x[-1]),
                       "P_mean": float(np.mean(P)), "phi_mean": float(np.mean(phi)),
                       "P_relRms": float(np.std(P) / np.mean(P)),
                       "phi_relRms": float(np.std(phi) / np.mean(phi)),
                       "_x": x, "_P": P, "_phi": phi})
    out = {"points": [{k: v for k, v in p.items() if not k.startswith("_")} for p in series]}
    if series:
        out["png"] = os.path.basename(plots.fig5_strain_series(series, os.path.join(outdir, "fig5_P_phi.png")))
    return out


# ----------------------------------------------------------------------------- Fig. 3
def fig3(summaries, outdir):
    """Seed Fig. 3 through ParaView for the two K = 0.065 points (network.py, pvbatch)."""
    from . import network
    out = []
    for eta_ratio, st in FIG3_POINTS:
        s = _find(summaries, eta_ratio, st)
        if s is None:
            continue
        prefix = os.path.join(outdir, f"fig3_eta{eta_ratio:g}_St{st:g}")
        entry = {"case": s.case, "etaRatio": eta_ratio, "St": st, "K_phi": s.mean("K_phi")}
        try:
            entry["network"] = network.render_force_network(
                os.path.join(s.casedir, "postProcessing", "contacts.xdmf"), prefix,
                title=f"eta_f = {eta_ratio:g} x water, St = {st:g}")
            entry["png"] = [os.path.basename(prefix + f"_{k}.png") for k in ("tangential", "rolling", "sliding")]
            # paths relative to the case and to results/: the JSON is committed
            entry["network"]["file"] = os.path.relpath(entry["network"]["file"], os.path.dirname(s.casedir))
            entry["network"]["images"] = {k: os.path.basename(v) for k, v in entry["network"]["images"].items()}
            with open(prefix + "_network.json", "w") as f:
                json.dump(entry["network"], f, indent=2)
        except RuntimeError as e:
            entry["error"] = str(e)
        out.append(entry)
    return out


# ----------------------------------------------------------------------------- check
def resolution_check(check_summaries, summaries):
    """Each check case (cases_check/<point>_<variant>) beside the matrix's same point:
    phi and mu differences with their combined standard errors."""
    base = {os.path.basename(s.casedir): s for s in summaries}
    rows = []
    for c in check_summaries:
        point, _, variant = os.path.basename(c.casedir).rpartition("_")
        b = base.get(point)
        row = {"case": c.case, "variant": variant, "point": point, **_case_key(c), **case_cost(c.casedir)}
        for q in ("phi", "mu", "slidingFraction"):
            row[q] = c.mean(q)
            row[q + "_stderr"] = c.stderr(q)
            if b is not None:
                row[q + "_base"] = b.mean(q)
                row["d" + q] = c.mean(q) - b.mean(q)
                row["d" + q + "_stderr"] = math.hypot(c.stderr(q), b.stderr(q))
        rows.append(row)
    return rows


# ----------------------------------------------------------------------------- build
def build(sweep_dir, doc_dir, render=True):
    """doc_dir/results/ (collect's files, Fig. 3 and 5, results.json) from the sweep's
    cases/ and cases_check/. Returns the path of results.json."""
    outdir = os.path.join(doc_dir, "results")
    os.makedirs(outdir, exist_ok=True)
    cases_dir = os.path.join(sweep_dir, "cases")
    summaries = io.load_sweep([cases_dir])
    table.write_csv(os.path.join(outdir, "table.csv"), summaries)
    t = table.sweep_arrays(summaries)
    result = F.analyse_sweep(t)
    from . import plots
    figs = [os.path.basename(p) for p in plots.sweep_figures(t, result, outdir)]
    points = []
    for s in summaries:
        row = {**_case_key(s), **case_cost(s.casedir)}
        for q in ("phi", "mu", "mu_n", "mu_t", "mu_h", "P_bottom", "slidingFraction", "J", "I"):
            row[q], row[q + "_stderr"] = s.mean(q), s.stderr(q)
        row["P_imposed"] = s.mean("P")
        row["strainWindow"] = [s.window["strainStart"], s.window["strainEnd"]]
        row["topWallFlagged"] = bool((s.raw.get("topWall") or {}).get("flagged", False))
        points.append(row)
    check_dir = os.path.join(sweep_dir, "cases_check")
    check = []
    if os.path.isdir(check_dir) and io.find_summaries([check_dir]):
        check = resolution_check(io.load_sweep([check_dir]), summaries)
    results = {
        "generatedBy": "bin/suspensionPost report",
        "seed": SEED,
        "points": points,
        "fits": F.jsonable(result),
        "tableI": F.jsonable(F.table_I(result)),
        "figures": figs,
        "fig5": fig5(summaries, outdir),
        "fig3": fig3(summaries, outdir) if render else [],
        "check": F.jsonable(check),
        "cost": {"points": len(points) + len(check),
                 "wallSeconds": sum(p["wallSeconds"] for p in points + check),
                 "matrixWallSeconds": sum(p["wallSeconds"] for p in points),
                 "checkWallSeconds": sum(p["wallSeconds"] for p in check)},
        "template": _template_cell(summaries[0].casedir),
    }
    path = os.path.join(outdir, "results.json")
    with open(path, "w") as f:
        json.dump(F.jsonable(results), f, indent=1)
    return path


def _template_cell(casedir):
    """Cell size and particle numbers of a matrix case (its shearCellDict and log.blockMesh)."""
    out = {}
    try:
        with open(os.path.join(casedir, "system", "shearCellDict")) as f:
            text = f.read()
        for key in ("Lx", "Ly", "Lz", "cellsPerD", "nMobile", "plateSpheresPerSide", "sizeSpread"):
            m = re.search(rf"^\s*{key}\s+([0-9.eE+-]+)\s*;", text, re.M)
            if m:
                out[key] = float(m.group(1))
    except OSError:
        pass
    out["cells"] = case_cost(casedir)["cells"]
    return out


# ----------------------------------------------------------------------------- page
def _f(v):
    """A JSON number back to a float (jsonable writes NaN as null)."""
    return math.nan if v is None else v


def _pm(v, se):
    return F.fmt_pm(_f(v), _f(se))


def _g(v, fmt="{:.3g}"):
    return "–" if v is None or (isinstance(v, float) and not math.isfinite(v)) else fmt.format(v)


def _hours(seconds):
    return f"{seconds / 3600:.2f} h"


def _group(R, mu_f):
    for g in R["fits"]["groups"]:
        if _near(g["mu_f"], mu_f):
            return g
    return None


def _seed_row(mu_f):
    for r in SEED["tableI"]:
        if _near(r["mu_f"], mu_f):
            return r
    return None


def _table_points(R):
    lines = ["| case | η_f/η_w | St | K_φ | φ | μ | μ_n | μ_t | μ_h | P_bottom/P | χ (sliding fraction) "
             "| steady window (strain) | largest overlap/d | wall [s] |", "|---" * 14 + "|"]
    for p in sorted(R["points"], key=lambda p: (p["mu_f"], -p["etaRatio"], p["St"])):
        P, P_se, P_imposed = _f(p.get("P_bottom")), _f(p.get("P_bottom_stderr")), _f(p.get("P_imposed"))
        lines.append("| {} | {:g} | {:g} | {:.3g} | {} | {} | {} | {} | {} | {} | {} | {:.1f}-{:.1f}{} | {} | {:.0f} |".format(
            p["case"], p["etaRatio"], p["St"], p["K_phi"], _pm(p["phi"], p["phi_stderr"]),
            _pm(p["mu"], p["mu_stderr"]), _pm(p["mu_n"], p["mu_n_stderr"]),
            _pm(p["mu_t"], p["mu_t_stderr"]), _pm(p["mu_h"], p["mu_h_stderr"]),
            _pm(P / P_imposed, P_se / P_imposed) if P_imposed > 0 else "–",
            _pm(p["slidingFraction"], p["slidingFraction_stderr"]),
            _f(p["strainWindow"][0]), _f(p["strainWindow"][1]), " (top wall!)" if p["topWallFlagged"] else "",
            _g(_f(p.get("maxOverlapOverD")), "{:.4f}"), p["wallSeconds"]))
    return "\n".join(lines)


def _table_I(R):
    lines = ["| μ_f | | φ_c | a_φ | α_φ | μ_c | a_μ | α_μ | points |", "|---" * 9 + "|"]
    for row in R["tableI"]:
        g = _group(R, row["mu_f"])
        s = _seed_row(row["mu_f"])
        pf = g["phi_Kphi_fitted"]
        lines.append("| {:g} | this solver, α_φ fitted | {} | {} | {} | {} | {} | {} | {} |".format(
            row["mu_f"], _pm(pf["phi_c"], pf["phi_c_se"]), _pm(pf["a_phi"], pf["a_phi_se"]),
            _pm(pf["alpha_phi"], pf["alpha_phi_se"]) + (" (at bound)" if pf.get("at_bound") else ""),
            _pm(row["mu_c"], row["mu_c_se"]), _pm(row["a_mu"], row["a_mu_se"]),
            _pm(row["alpha_mu"], row["alpha_mu_se"]) + (" (at bound)" if g["mu_Kmu"].get("at_bound") else ""),
            row["n_cases"]))
        lines.append("| {:g} | this solver, α_φ = {:g} imposed | {} | {} | {:g} | | | | {} |".format(
            row["mu_f"], row["alpha_phi"], _pm(row["phi_c"], row["phi_c_se"]),
            _pm(row["a_phi"], row["a_phi_se"]), row["alpha_phi"], row["n_cases"]))
        if s:
            lines.append("| {:g} | seed (Table I) | {} | {:g} | {:g} | {} | {:g} | {:g} | |".format(
                s["mu_f"], _pm(s["phi_c"], s["phi_c_se"]), s["a_phi"], s["alpha_phi"],
                _pm(s["mu_c"], s["mu_c_se"]), s["a_mu"], s["alpha_mu"]))
    return "\n".join(lines)


def _collapse(R):
    out = ["The rms of the scatter is in units of each α's own φ_c or μ_c; the rms of y/fit − 1 "
           "and χ²_red (weighted by the points' standard errors) compare the α's directly.\n"]
    for g in R["fits"]["groups"]:
        out.append(f"**μ_f = {g['mu_f']:g}** ({g['n_cases']} points)\n")
        out.append("| law | α | rms of the scatter | rms of y/fit − 1 | χ²_red |\n|---|---|---|---|---|")
        for law, rows, what in (("φ", g["phi_collapse_scatter"], "1 − φ/φ_c about a_φ K^½"),
                                ("μ", g["mu_collapse_scatter"], "μ/μ_c − 1 about a_μ K^½")):
            for r in rows:
                out.append("| {} ({}) | {}{} | {:.4f} | {:.4f} | {} |".format(
                    law, what, _g(r["alpha"]), " (fitted)" if r["label"] == "fitted" else "",
                    _f(r["rms"]), _f(r.get("rel_rms")), _g(r["chi2_red"])))
        o = g["alpha_order"]
        if o.get("n_boot"):
            lo, hi = o["log10_ratio_95"]
            out.append(
                "\nα_μ/α_φ = {:.3g} (α_φ = {:.3g}, α_μ = {:.3g}); α_μ < α_φ in {:.0f} % of {} resamples "
                "of the points; 95 % interval of α_μ/α_φ: {:.3g} to {:.3g}. The seed's finding "
                "α_μ < α_φ {}.\n".format(
                    o["ratio"], o["alpha_phi"], o["alpha_mu"], 100 * o["fraction_mu_below_phi"],
                    o["n_boot"], 10 ** lo, 10 ** hi,
                    "holds at 95 % confidence" if hi < 0 else
                    "is the likelier order but not at 95 % confidence" if o["fraction_mu_below_phi"] > 0.5
                    else "does not hold here"))
        else:
            out.append(f"\nα order: {o.get('note', 'not computed')}\n")
    return "\n".join(out)


def _chi(R):
    out = ["| μ_f | viscosity | slope dχ/dlog₁₀St | rises at every step | c of χ = cSt/(1+cSt) |",
           "|---|---|---|---|---|"]
    for g in R["fits"]["groups"]:
        cs = {round(r["eta_f"] / WATER): r for r in g["chi_St_by_eta"]}
        for r in g["chi_trend_by_eta"]:
            c = cs.get(round(r["eta_f"] / WATER), {})
            out.append("| {:g} | {:g} η_w | {} | {} | {} |".format(
                g["mu_f"], r["eta_f"] / WATER, _pm(r["slope"], r["slope_se"]),
                "yes" if r.get("rises_at_every_step") else "no", _pm(c.get("c", math.nan), c.get("c_se", math.nan))))
    out.append("")
    for g in R["fits"]["groups"]:
        c, j = g["chi_St"], g["chi_jamming"]
        out.append("μ_f = {:g}: all viscosities together c = {} (St_half = 1/c = {}); against "
                   "x = St Δφ/φ_c the seed's parameter-free x^½/(1+x^½) leaves an rms of {}, and a "
                   "free prefactor c' in (c'x)^½/(1+(c'x)^½) fits c' = {}.".format(
                       g["mu_f"], _pm(c["c"], c["c_se"]), _g(c.get("St_half")), _g(j.get("rms")),
                       _pm(j.get("c", math.nan), j.get("c_se", math.nan))))
    return "\n".join(out)


def _split(R):
    out = ["| μ_f | part | b, n (seed) | a (this solver) | χ²_red |", "|---|---|---|---|---|"]
    for g in R["fits"]["groups"]:
        for name, f in g["stress_split"].items():
            out.append("| {:g} | {} | {:g}, {:g} | {} | {} |".format(
                g["mu_f"], name, f["b"], f["n_exp"], _pm(f["a"], f["a_se"]), _g(f["chi2_red"])))
    return "\n".join(out)


def _check(R):
    if not R["check"]:
        return "Not run (no `cases_check/`): `tutorials/sweeps/viscousInertial/Allrun -check`."
    out = ["| point | variant | cells | φ | Δφ vs matrix | μ | Δμ vs matrix | Δχ | wall [s] |",
           "|---" * 9 + "|"]
    for r in R["check"]:
        out.append("| {} | {} | {:.0f} | {} | {} | {} | {} | {} | {:.0f} |".format(
            r["point"], r["variant"], _f(r["cells"]), _pm(r["phi"], r["phi_stderr"]),
            _pm(r.get("dphi", math.nan), r.get("dphi_stderr", math.nan)), _pm(r["mu"], r["mu_stderr"]),
            _pm(r.get("dmu", math.nan), r.get("dmu_stderr", math.nan)),
            _pm(r.get("dslidingFraction", math.nan), r.get("dslidingFraction_stderr", math.nan)),
            r["wallSeconds"]))
    return "\n".join(out)


def _fig3(R):
    out = []
    for e in R["fig3"]:
        out.append(f"**η_f = {e['etaRatio']:g} η_w, St = {e['St']:g}** (K_φ = {e['K_phi']:.3g}, case {e['case']})\n")
        if "error" in e:
            out.append(f"Not rendered: {e['error']}\n")
            continue
        n = e["network"]
        out.append(" ".join(f"![{k}](results/{p})" for k, p in zip(("tangential", "rolling", "sliding"), e["png"])))
        out.append(f"\nSnapshot t = {_g(n['time'])} s (the last write), {n['n_contacts']} contacts, "
                   f"mean total contact force <|F|> = {_g(n['mean_total_force'])} N; colour and tube "
                   "width: |F_t|/<|F|>, one scale for the three images.\n")
        out.append("| set | contacts | mean abs(F_t)/<abs(F)> | max |\n|---|---|---|---|")
        for k in ("tangential", "rolling", "sliding"):
            out.append(f"| {k} | {n[k]['count']} | {_g(n[k]['mean'])} | {_g(n[k]['max'])} |")
        out.append("")
    return "\n".join(out) if out else "Not rendered (the two K = 0.065 points are not in the sweep output)."


def _fig5(R):
    f = R["fig5"]
    if not f["points"]:
        return "The three Stokes numbers are not in the sweep output."
    out = [f"![Fig. 5](results/{f['png']})\n",
           "P is the suspension's normal stress on the bottom plate: the free top plate moves so "
           "that its own balances the imposed load at every step, and the response shows in φ. "
           "Relative rms over the steady window:\n",
           "| St | η_f/η_w | window (strain) | rms P/P̄ | rms φ/φ̄ |",
           "|---|---|---|---|---|"]
    for p in f["points"]:
        out.append("| {:g} | {:g} | {:.1f}-{:.1f} | {:.4f} | {:.5f} |".format(
            p["St"], p["etaRatio"], p["strainStart"], p["strainEnd"], p["P_relRms"], p["phi_relRms"]))
    pts = sorted(f["points"], key=lambda p: p["St"])
    if len(pts) >= 2:
        lo, hi = pts[0], pts[-1]
        falls = hi["phi_relRms"] < lo["phi_relRms"]
        out.append(
            "\nThe seed: the top plate fluctuates less at high St (a fluidised, sliding suspension) "
            "than at St = 0.0125 (a rolling network coupling the plate to the pressure). Here the "
            "plate position, φ, fluctuates {} at St = {:g} than at St = {:g} (relative rms {:.4f} "
            "against {:.4f}). P on the bottom plate fluctuates {} at high St ({:.3f} against "
            "{:.3f}), sampled every step: collisions there are impulses.".format(
                "less" if falls else "more", hi["St"], lo["St"], hi["phi_relRms"], lo["phi_relRms"],
                "more" if hi["P_relRms"] > lo["P_relRms"] else "less", hi["P_relRms"], lo["P_relRms"]))
    return "\n".join(out)


def _findings(R):
    """Bullets comparing this solver with the seed, every number from R."""
    out = []
    g = _group(R, REFERENCE_FRICTION)
    seed = _seed_row(REFERENCE_FRICTION)
    if g:
        pf, mk = g["phi_Kphi_fitted"], g["mu_Kmu"]
        out.append(
            "- **μ_f = {:g}.** α_φ fitted = {} (seed 0.1 imposed), a_φ = {} (seed {:g}); α_μ = {} "
            "(seed {:g}), a_μ = {} (seed {:g}). φ_c = {} and μ_c = {} are below the seed's {} and {}."
            .format(REFERENCE_FRICTION, _pm(pf["alpha_phi"], pf["alpha_phi_se"]),
                    _pm(pf["a_phi"], pf["a_phi_se"]), seed["a_phi"],
                    _pm(mk["alpha_mu"], mk["alpha_mu_se"]), seed["alpha_mu"],
                    _pm(mk["a_mu"], mk["a_mu_se"]), seed["a_mu"],
                    _pm(pf["phi_c"], pf["phi_c_se"]), _pm(mk["mu_c"], mk["mu_c_se"]),
                    _pm(seed["phi_c"], seed["phi_c_se"]), _pm(seed["mu_c"], seed["mu_c_se"])))
    ref = [p for p in R["points"] if _near(p["mu_f"], REFERENCE_FRICTION)]
    dense = [p for p in ref if _f(p["K_phi"]) <= 0.0031]
    loose = [p for p in ref if _f(p["K_phi"]) >= 0.064]
    if dense and loose:
        share = [_f(p["mu_t"]) / _f(p["mu"]) for p in dense]
        share_loose = [_f(p["mu_t"]) / _f(p["mu"]) for p in loose]
        out.append(
            "- **The tangential part.** At K_φ ≤ 0.003 (μ_f = {:g}, {} points) μ_t/μ lies between "
            "{:.3f} and {:.3f}, at K_φ ≥ 0.065 ({} points) between {:.3f} and {:.3f}{}. The seed "
            "finds μ_t the most divergent part (Fig. 2b).".format(
                REFERENCE_FRICTION, len(dense), min(share), max(share), len(loose), min(share_loose),
                max(share_loose), ": the plates' shear stress is carried mostly by the normal contacts, μ_n"
                if max(share + share_loose) < 0.5 else ""))
    if ref and g:
        chis = sorted(ref, key=lambda p: _f(p["slidingFraction"]))
        trend = g["chi_trend_by_eta"]
        rising = [f"{r['eta_f'] / WATER:g} η_w" for r in trend if r.get("rises_at_every_step")]
        not_rising = [f"{r['eta_f'] / WATER:g} η_w" for r in trend if not r.get("rises_at_every_step")]
        by_eta = sorted(g["chi_St_by_eta"], key=lambda r: -r["eta_f"])
        cs = ", ".join("{:g} η_w: {}".format(r["eta_f"] / WATER, _pm(r["c"], r["c_se"])) for r in by_eta)
        c_falls = all(_f(a["c"]) > _f(b["c"]) for a, b in zip(by_eta, by_eta[1:]))
        out.append(
            "- **χ.** The sliding fraction of the mobile-mobile contacts ranges over {:.2f} (St = {:g}) "
            "to {:.2f} (St = {:g}) at μ_f = {:g}. It rises at every step in St at {}{}. The fitted c "
            "of χ = cSt/(1 + cSt) per viscosity ({}) {}. The "
            "seed's parameter-free form against St Δφ/φ_c (Fig. 4b) leaves an rms of {}. What counts as "
            "sliding depends on the contact stiffness (benchmarks/longRun/README.md: χ changed with "
            "T_c where φ and μ had converged).".format(
                _f(chis[0]["slidingFraction"]), chis[0]["St"], _f(chis[-1]["slidingFraction"]),
                chis[-1]["St"], REFERENCE_FRICTION, ", ".join(rising) or "no viscosity",
                f"; not at {', '.join(not_rising)}" if not_rising else "", cs,
                "put the transition at lower St for higher viscosity, as in the seed's Fig. 4a" if c_falls
                else "do not order with the viscosity as in the seed's Fig. 4a",
                _g(g["chi_jamming"].get("rms"))))
    over = [p for p in R["points"] if _f(p.get("maxOverlapOverD")) > 0.01]
    if R["points"]:
        out.append("- **Contact stiffness.** Each point's contact time holds a static load of 100 P d² at "
                   "an overlap of 1 % of d (runSweep `contact_time`). The largest overlap of a run was "
                   "above 1 % of d at {} of {} points (at most {:.4f} d){}.".format(
                       len(over), len(R["points"]),
                       max(_f(p.get("maxOverlapOverD")) for p in R["points"]),
                       ": " + ", ".join(p["case"] for p in over) +
                       " (collisions at high I go deeper than the static load)" if over else ""))
    for variant, what in (("dh10", "Resolution (d/h = 10 against 6)"),
                          ("seedCell", "Cell size (the seed's 10 × 10 d cell against 6 × 6 d)")):
        rows = [r for r in R["check"] if r["variant"] == variant and r.get("dphi") is not None]
        if not rows:
            continue
        within = sum(abs(_f(r["dphi"])) <= 2 * _f(r["dphi_stderr"]) for r in rows)
        out.append("- **{}.** Δφ = {}; Δμ = {} (points at η_f = {} η_w); Δφ is within two standard errors "
                   "at {} of {} points.".format(
                       what, ", ".join(_pm(r["dphi"], r["dphi_stderr"]) for r in rows),
                       ", ".join(_pm(r["dmu"], r["dmu_stderr"]) for r in rows),
                       ", ".join(f"{r['etaRatio']:g}" for r in rows), within, len(rows)))
    frictions = sorted(R["fits"]["groups"], key=lambda g: g["mu_f"])
    if len(frictions) > 1:
        pcs = ", ".join(_pm(g["phi_Kphi_fitted"]["phi_c"], g["phi_Kphi_fitted"]["phi_c_se"]) for g in frictions)
        ams = ", ".join(_pm(g["mu_Kmu"]["alpha_mu"], g["mu_Kmu"]["alpha_mu_se"]) for g in frictions)
        mfs = ", ".join(f"{g['mu_f']:g}" for g in frictions)
        out.append(
            "- **Friction** (μ_f = {}): φ_c = {} (the seed: falling with μ_f, 0.60, 0.58, 0.55); "
            "α_μ = {} (the seed: falling, 0.029, 0.0156, 0.00875). μ_f 0.5 and 0.8 have {} points "
            "each.".format(mfs, pcs, ams, "/".join(str(g["n_cases"]) for g in frictions[1:])))
    return "\n".join(out)


def write_page(results_json, page):
    """doc/results.md from results.json alone."""
    with open(results_json) as f:
        R = json.load(f)
    T, S = R["template"], SEED["cell"]
    cost = R["cost"]
    figs = "\n\n".join(f"![{p}](results/{p})" for p in R["figures"])
    g0 = _group(R, REFERENCE_FRICTION)
    pf = g0["phi_Kphi_fitted"] if g0 else {}
    seed0 = _seed_row(REFERENCE_FRICTION)
    text = f"""# Results: the seed's viscous-inertial study on suspensionFoam

This page is written by `bin/suspensionPost report` from `doc/results/results.json`; every
number of this solver below is read from that file (and the CSV and PNG files beside it), none
is typed in. The seed's numbers are the paper's (Konidena et al., `../shared/seeds/000_efc64574258801a7.txt`,
Table I and its text).

## How to rerun it (fresh clone, 2 cores)

```sh
etc/installDependencies && source etc/bashrc && ./Allwmake -j 2
tutorials/sweeps/viscousInertial/Allrun                  # the matrix, two points at a time
tutorials/sweeps/viscousInertial/Allrun -check -strain 10  # resolution and size check
bin/suspensionPost report tutorials/sweeps/viscousInertial -o doc   # doc/results/ and this page
```

Cost of the run behind this page: {cost['points']} points, the solver's wall time summed over
them {_hours(cost['wallSeconds'])} (matrix {_hours(cost['matrixWallSeconds'])}, check
{_hours(cost['checkWallSeconds'])}). The sweep runs each point on one rank, two at a time on the
2 cores, so the elapsed time is about half the sum, {_hours(cost['wallSeconds'] / 2)}. The wall
times are the solver logs' ClockTime: on a shared machine they include the other jobs' load.

## The cell beside the paper's

| | this study (matrix) | seed |
|---|---|---|
| box (x × y × z) | {_g(T.get('Lx'))} × {_g(T.get('Ly'))} × {_g(T.get('Lz'))} d (y: plates and reservoir) | {S['Lx_d']:g} × {S['Ly_d']:g} × {S['Lz_d']:g} d |
| resolution | d/h = {_g(T.get('cellsPerD'))}, {_g(T.get('cells'), '{:.0f}')} cells | d/h = {S['d_over_h']}, {S['cells'][0]} × {S['cells'][1]} × {S['cells'][2]} cells |
| spheres | {_g(T.get('nMobile'), '{:.0f}')} mobile + 2 × {_g(T.get('plateSpheresPerSide'), '{:.0f}')}² plate | {S['mobile']} mobile + {S['plate']} plate |
| size spread | {_g(T.get('sizeSpread'))} | 0.05 |

Every point: St = ρ_p γ̇ d²/η_f from γ̇ at η_f = 10, 100, 1000 η_w; P from the target K_φ =
J + 0.1 I²; deltaT from the plates' Courant number 0.45; the contact time from the point's P
and γ̇ (runSweep.py `contact_time`); the steady window found by the rheometry (transient cut).

## The points

{_table_points(R)}

## Table I

{_table_I(R)}

## The collapse quantified

{_collapse(R)}

## Figures 1, 2, 4 (and 6 with several frictions)

{figs}

### The μ split (seed Fig. 2: μ_X/μ_c = b + a K_φ^n with the seed's b and n)

{_split(R)}

### χ (seed Fig. 4; χ = n_S/(n_S + n_R) of the mobile-mobile contacts)

{_chi(R)}

## Figure 3: force networks at K = 0.065

{_fig3(R)}

## Figure 5: P and φ against strain

{_fig5(R)}

## Resolution and size check

{_check(R)}

## What agrees, what differs, and why

{_findings(R)}
- **Confinement and size.** The matrix runs on the tutorial cell, {_g(T.get('Lx'))} × {_g(T.get('Lz'))} d in
  the periodic directions with {_g(T.get('nMobile'), '{:.0f}')} mobile spheres, against the paper's
  {S['Lx_d']} × {S['Lz_d']} d and {S['mobile']}, and its gap is a few diameters; the size check
  above measures what that changes.
- **Resolution.** d/h = {_g(T.get('cellsPerD'))} against the paper's {S['d_over_h']}: the lubrication
  below a cell is the DEM's model in both, but the resolved part of the near field is coarser here;
  the d/h = 10 rows of the check measure it.
- **Strain per point.** Each point runs a fixed strain (runSweep `-strain`); the steady window is
  what is left after the rheometry's transient cut (column above). The paper's run length is not stated.
"""
    with open(page, "w", encoding="utf-8") as f:
        f.write(text)
    return page

"""PNG figures in the manner of the seed paper's figures (matplotlib, Agg backend).

Sweep figures (one set per friction value mu_f, file names carry it as ``muf<value>``):

* ``fig1_rheology_muf*.png``   seed Fig. 1: (a) phi/phi_c vs K_phi with the single fit,
  (b) mu/mu_c vs K_phi with one fit per viscosity, (c) mu/mu_c vs K_mu with the single fit
  (the seed's inset, drawn as its own panel)
* ``fig2_stress_split_muf*.png``  seed Fig. 2: mu_h, mu_n, mu_t over mu_c vs K_phi with the fits
* ``fig4_chi_muf*.png``        seed Fig. 4: (a) chi vs St, (b) chi vs St dphi/phi_c (chi: slidingFraction)
* ``fig6_friction.png``        seed Fig. 6 (friction): every mu_f together (two or more mu_f)

Per case: ``fig5_P_phi.png`` (seed Fig. 5): P and phi against strain with the steady window
shaded, and mu when the series has it.
"""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.ticker  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import fits as F  # noqa: E402

MARKERS = ["o", "s", "^", "D", "v", "<", ">", "p", "h", "*"]
COLORS = plt.rcParams["axes.prop_cycle"].by_key()["color"]
WATER = 1e-3  # Pa s; the seed quotes eta_f in units of water's viscosity


def _eta_label(eta):
    return f"$\\eta_f$ = {eta:g} Pa s ({eta / WATER:g} $\\eta_w$)"


def _style(i):
    return {"marker": MARKERS[i % len(MARKERS)], "color": COLORS[i % len(COLORS)],
            "linestyle": "none", "markersize": 5, "capsize": 2, "elinewidth": 0.8}


def _kgrid(k):
    k = k[np.isfinite(k) & (k > 0)]
    if k.size == 0:
        return np.geomspace(1e-4, 1, 50)
    return np.geomspace(k.min() / 1.5, k.max() * 1.5, 100)


def _errorbar(ax, x, y, yerr, i, label):
    yerr = None if yerr is None or not np.any(np.isfinite(yerr)) else np.nan_to_num(yerr)
    ax.errorbar(x, y, yerr=yerr, label=label, **_style(i))


def _save(fig, path, **adjust):
    """Fixed margins (tight_layout costs ~0.5 s a figure on log axes) and write the PNG."""
    for a in fig.axes:
        for axis in (a.xaxis, a.yaxis):
            if axis.get_scale() == "log":
                axis.set_minor_formatter(matplotlib.ticker.NullFormatter())
                axis.set_minor_locator(matplotlib.ticker.LogLocator(subs=(2.0, 5.0)))
    w = fig.get_figwidth()
    margins = {"left": 0.8 / w, "right": 1 - 0.15 / w, "bottom": 0.13, "top": 0.87,
               "wspace": 0.3}
    margins.update(adjust)
    fig.subplots_adjust(**margins)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def _col(t, name, mask):
    return F._col(t, name)[mask]


def fig1(t, mask, g, path):
    """Seed Fig. 1 for one friction value."""
    ap = g["alpha_phi"]
    J, I = _col(t, "J", mask), _col(t, "I", mask)
    Kphi = F.K(J, I, ap)
    eta = _col(t, "eta_f", mask)
    pf, mf = g["phi"], g["mu_Kmu"]
    phi_c, mu_c, alpha_mu = pf["phi_c"], mf["mu_c"], mf["alpha_mu"]
    Kmu = F.K(J, I, alpha_mu) if np.isfinite(alpha_mu) else np.full_like(J, np.nan)
    phi, phi_se = _col(t, "phi", mask), _col(t, "phi_stderr", mask)
    mu, mu_se = _col(t, "mu", mask), _col(t, "mu_stderr", mask)
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.3))
    by_eta = {r["eta_f"]: r for r in g["mu_Kphi_by_eta"]}
    for i, (e, em) in enumerate(F._groups(eta)):
        lab = _eta_label(e)
        _errorbar(ax[0], Kphi[em], phi[em] / phi_c, phi_se[em] / phi_c, i, lab)
        _errorbar(ax[1], Kphi[em], mu[em] / mu_c, mu_se[em] / mu_c, i, lab)
        _errorbar(ax[2], Kmu[em], mu[em] / mu_c, mu_se[em] / mu_c, i, lab)
        r = by_eta.get(e)
        if r is not None and np.isfinite(r["a_mu"]):
            kk = _kgrid(Kphi[em])
            ax[1].plot(kk, 1 + r["a_mu"] * np.sqrt(kk), "-", color=COLORS[i % len(COLORS)],
                       lw=1, label=f"fit $a_\\mu$ = {r['a_mu']:.3g}")
    kk = _kgrid(Kphi)
    if np.isfinite(pf["a_phi"]):
        ax[0].plot(kk, 1 - pf["a_phi"] * np.sqrt(kk), "k-", lw=1,
                   label=f"$\\phi_c(1-a_\\phi K_\\phi^{{1/2}})$, $\\phi_c$={phi_c:.3g}, "
                         f"$a_\\phi$={pf['a_phi']:.3g}")
    if np.isfinite(mf["a_mu"]):
        km = _kgrid(Kmu)
        ax[2].plot(km, 1 + mf["a_mu"] * np.sqrt(km), "k-", lw=1,
                   label=f"$\\mu_c(1+a_\\mu K_\\mu^{{1/2}})$, $\\mu_c$={mu_c:.3g}, "
                         f"$a_\\mu$={mf['a_mu']:.3g}")
    ax[0].set_ylabel(r"$\phi/\phi_c$")
    ax[1].set_ylabel(r"$\mu/\mu_c$")
    ax[2].set_ylabel(r"$\mu/\mu_c$")
    ax[0].set_xlabel(f"$K_\\phi = J + {ap:g} I^2$")
    ax[1].set_xlabel(f"$K_\\phi = J + {ap:g} I^2$")
    ax[2].set_xlabel(f"$K_\\mu = J + {alpha_mu:.3g} I^2$" if np.isfinite(alpha_mu) else "$K_\\mu$")
    for a, lab in zip(ax, "abc"):
        a.set_xscale("log")
        a.set_title(f"({lab})", loc="left")
        a.legend(fontsize=7)
    fig.suptitle(f"$\\mu_f$ = {g['mu_f']:g}")
    return _save(fig, path)


def fig2(t, mask, g, path):
    """Seed Fig. 2: stress split over mu_c against K_phi with the fits."""
    Kphi = F.K(_col(t, "J", mask), _col(t, "I", mask), g["alpha_phi"])
    mu_c = g["mu_Kmu"]["mu_c"]
    eta = _col(t, "eta_f", mask)
    names = [n for n in F.STRESS_SPLIT if n in t and np.any(np.isfinite(_col(t, n, mask)))]
    fig, ax = plt.subplots(1, max(len(names), 1), figsize=(4.6 * max(len(names), 1), 4.2),
                           squeeze=False)
    ax = ax[0]
    if not names:
        ax[0].text(0.5, 0.5, "no mu_h / mu_n / mu_t in the summaries", ha="center",
                   transform=ax[0].transAxes)
    for a, n in zip(ax, names):
        y, ys = _col(t, n, mask) / mu_c, _col(t, n + "_stderr", mask) / mu_c
        for i, (e, em) in enumerate(F._groups(eta)):
            _errorbar(a, Kphi[em], y[em], ys[em], i, _eta_label(e))
        r = g["stress_split"].get(n)
        if r and np.isfinite(r["a"]):
            kk = _kgrid(Kphi)
            a.plot(kk, r["b"] + r["a"] * kk ** r["n_exp"], "k-", lw=1,
                   label=f"{r['b']:g} + {r['a']:.3g} $K_\\phi^{{{r['n_exp']:g}}}$")
        a.set_xscale("log")
        finite = y[np.isfinite(y)]
        if n != "mu_n" and finite.size and np.all(finite > 0):
            a.set_yscale("log")
        sub = n.split("_")[1]
        a.set_ylabel(f"$\\mu_{sub}/\\mu_c$")
        a.set_xlabel(r"$K_\phi$")
        a.legend(fontsize=7)
    fig.suptitle(f"$\\mu_f$ = {g['mu_f']:g}, $\\mu_c$ = {mu_c:.3g}")
    return _save(fig, path)


def fig4(t, mask, g, path):
    """Seed Fig. 4: chi against St and against St dphi/phi_c."""
    # chi: the sliding fraction n_S/(n_S + n_R) of the mobile-mobile contacts (doc/rheometry.md)
    St, chi = _col(t, "St", mask), _col(t, "slidingFraction", mask)
    chi_se = _col(t, "slidingFraction_stderr", mask)
    phi = _col(t, "phi", mask)
    phi_c = g["phi"]["phi_c"]
    x = St * (phi_c - phi) / phi_c
    eta = _col(t, "eta_f", mask)
    by_eta = {r["eta_f"]: r for r in g["chi_St_by_eta"]}
    fig, ax = plt.subplots(1, 2, figsize=(10, 4.2))
    for i, (e, em) in enumerate(F._groups(eta)):
        _errorbar(ax[0], St[em], chi[em], chi_se[em], i, _eta_label(e))
        pos = em & (x > 0)
        _errorbar(ax[1], x[pos], chi[pos], chi_se[pos], i, _eta_label(e))
        r = by_eta.get(e)
        if r is not None and np.isfinite(r["c"]):
            ss = _kgrid(St[em])
            ax[0].plot(ss, F.chi_St_model(ss, r["c"]), "-", color=COLORS[i % len(COLORS)], lw=1,
                       label=f"c = {r['c']:.3g}")
    r = g["chi_St"]
    if np.isfinite(r["c"]):
        ss = _kgrid(St)
        ax[0].plot(ss, F.chi_St_model(ss, r["c"]), "k--", lw=1,
                   label=f"all: c St/(1+c St), c = {r['c']:.3g}")
    xx = _kgrid(x)
    ax[1].plot(xx, F.chi_jamming_model(xx), "k-", lw=1,
               label=r"$(St\,\Delta\phi/\phi_c)^{1/2}/[1+(St\,\Delta\phi/\phi_c)^{1/2}]$")
    ax[0].set_xlabel("St")
    ax[1].set_xlabel(r"St $\Delta\phi/\phi_c$")
    for a, lab in zip(ax, "ab"):
        a.set_xscale("log")
        a.set_ylabel(r"$\chi = n_S/(n_S + n_R)$, mobile-mobile")
        a.set_title(f"({lab})", loc="left")
        a.legend(fontsize=7)
    fig.suptitle(f"$\\mu_f$ = {g['mu_f']:g}")
    return _save(fig, path)


def fig6(t, result, path):
    """Seed Fig. 6: phi/phi_c and mu/mu_c vs K_phi, and mu/mu_c vs K_mu, for every mu_f."""
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.3))
    for i, (g, (muf, mask)) in enumerate(zip(result["groups"], F._groups(F._col(t, "mu_f")))):
        J, I = _col(t, "J", mask), _col(t, "I", mask)
        Kphi = F.K(J, I, g["alpha_phi"])
        phi_c, mu_c, am = g["phi"]["phi_c"], g["mu_Kmu"]["mu_c"], g["mu_Kmu"]["alpha_mu"]
        lab = f"$\\mu_f$ = {muf:g}"
        _errorbar(ax[0], Kphi, _col(t, "phi", mask) / phi_c, _col(t, "phi_stderr", mask) / phi_c,
                  i, lab)
        _errorbar(ax[1], Kphi, _col(t, "mu", mask) / mu_c, _col(t, "mu_stderr", mask) / mu_c, i,
                  lab)
        if np.isfinite(am):
            Kmu = F.K(J, I, am)
            _errorbar(ax[2], Kmu, _col(t, "mu", mask) / mu_c, _col(t, "mu_stderr", mask) / mu_c,
                      i, lab + f", $\\alpha_\\mu$ = {am:.3g}")
            km = _kgrid(Kmu)
            ax[2].plot(km, 1 + g["mu_Kmu"]["a_mu"] * np.sqrt(km), "-",
                       color=COLORS[i % len(COLORS)], lw=1)
        kk = _kgrid(Kphi)
        ax[0].plot(kk, 1 - g["phi"]["a_phi"] * np.sqrt(kk), "-", color=COLORS[i % len(COLORS)],
                   lw=1)
    for a, lab, xl, yl in zip(ax, "abc", [r"$K_\phi$", r"$K_\phi$", r"$K_\mu$"],
                              [r"$\phi/\phi_c$", r"$\mu/\mu_c$", r"$\mu/\mu_c$"]):
        a.set_xscale("log")
        a.set_xlabel(xl)
        a.set_ylabel(yl)
        a.set_title(f"({lab})", loc="left")
        a.legend(fontsize=7)
    return _save(fig, path)


def sweep_figures(t, result, outdir):
    """Every sweep figure into ``outdir``; returns the paths written."""
    paths = []
    for g, (muf, mask) in zip(result["groups"], F._groups(F._col(t, "mu_f"))):
        tag = f"muf{muf:g}"
        paths.append(fig1(t, mask, g, os.path.join(outdir, f"fig1_rheology_{tag}.png")))
        paths.append(fig2(t, mask, g, os.path.join(outdir, f"fig2_stress_split_{tag}.png")))
        paths.append(fig4(t, mask, g, os.path.join(outdir, f"fig4_chi_{tag}.png")))
    if len(result["groups"]) > 1:
        paths.append(fig6(t, result, os.path.join(outdir, "fig6_friction.png")))
    return paths


def case_figure(series, path, window=None, title=None, means=None):
    """Seed Fig. 5 for one case: P (top and bottom plate) and phi against strain.

    ``series``: dict from io.load_rheology_dat; ``window``: summary window (strainStart,
    strainEnd) shaded; ``means``: summary means drawn as dashed lines.
    """
    x = series.get("strain")
    xlabel = r"strain $\dot\gamma t$"
    if x is None:
        x, xlabel = series["time"], "time [s]"
    panels = [("P", [("P_top", "top plate"), ("P_bottom", "bottom plate"), ("P", "P")],
               "P [Pa]"),
              ("phi", [("phi", r"$\phi$")], r"$\phi$")]
    if "mu" in series:
        panels.append(("mu", [("mu", r"$\mu$"), ("mu_n", r"$\mu_n$"), ("mu_t", r"$\mu_t$"),
                              ("mu_h", r"$\mu_h$")], r"$\mu$"))
    fig, ax = plt.subplots(len(panels), 1, figsize=(8, 2.6 * len(panels)), sharex=True)
    for a, (key, cols, ylabel) in zip(np.atleast_1d(ax), panels):
        drawn = False
        for c, lab in cols:
            if c in series and np.any(np.isfinite(series[c])):
                a.plot(x, series[c], lw=0.8, label=lab)
                drawn = True
        if window is not None:
            s0, s1 = window.get("strainStart", math.nan), window.get("strainEnd", math.nan)
            if np.isfinite(s0) and np.isfinite(s1) and "strain" in series:
                a.axvspan(s0, s1, color="0.85", zorder=0, label="steady window")
        if means is not None and np.isfinite(means.get(key, math.nan)):
            a.axhline(means[key], color="k", ls="--", lw=0.8, label="mean")
        a.set_ylabel(ylabel)
        if drawn:
            a.legend(fontsize=7, loc="best")
        else:
            a.text(0.5, 0.5, f"no {key} column", ha="center", transform=a.transAxes)
    np.atleast_1d(ax)[-1].set_xlabel(xlabel)
    if title:
        fig.suptitle(title)
    n = len(panels)
    return _save(fig, path, left=0.12, right=0.97, bottom=0.35 / (2.6 * n) + 0.04,
                 top=1 - 0.45 / (2.6 * n), hspace=0.12)


def fig5_strain_series(series, path):
    """Seed Fig. 5: (a) P_bottom/mean and (b) phi/mean against the strain of the steady
    window, one line per Stokes number. ``series``: dicts with St, etaRatio and the window's
    strain (_x), P_bottom (_P) and phi (_phi)."""
    fig, ax = plt.subplots(2, 1, figsize=(7, 5.6), sharex=True)
    for i, s in enumerate(series):
        x = s["_x"] - s["_x"][0]
        lab = f"St = {s['St']:g} ({s['etaRatio']:g} $\\eta_w$)"
        ax[0].plot(x, s["_P"] / s["P_mean"], lw=0.8, color=COLORS[i % len(COLORS)], label=lab)
        ax[1].plot(x, s["_phi"] / s["phi_mean"], lw=0.8, color=COLORS[i % len(COLORS)], label=lab)
    ax[0].set_ylabel(r"$P/\bar P$ (bottom plate)")
    ax[1].set_ylabel(r"$\phi/\bar\phi$")
    ax[1].set_xlabel(r"strain $\dot\gamma\,\delta t$ in the steady window")
    ax[0].set_title("(a)", loc="left")
    ax[1].set_title("(b)", loc="left")
    ax[0].legend(fontsize=7)
    return _save(fig, path, left=0.13, right=0.97, bottom=0.09, top=0.94, hspace=0.15)

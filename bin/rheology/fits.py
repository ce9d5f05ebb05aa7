"""Fits of the seed paper (Konidena et al., doc/postProcessing.md has the equations).

* phi = phi_c (1 - a_phi K^(1/2)),  K = K_phi = J + alpha_phi I^2        (Fig. 1a, Table I)
* mu  = mu_c (1 + a_mu K^(1/2)),    K = K_mu  = J + alpha_mu I^2, alpha_mu by best collapse
                                                                          (Fig. 1b inset, Table I)
* mu  = mu_c (1 + a_mu K_phi^(1/2)) per viscosity, mu_c fixed            (Fig. 1b)
* mu_X / mu_c = b + a K_phi^n  (mu_h: b=0, n=1.5; mu_n: b=1, n=0.5; mu_t: b=0.04, n=0.75) (Fig. 2)
* chi = c St / (1 + c St)                                                  (Fig. 4a)
* chi = x^(1/2) / (1 + x^(1/2)),  x = St dphi/phi_c, dphi = phi_c - phi    (Fig. 4b)

All fits are (weighted) least squares with scipy. With weights (the standard errors of the
steady-window means) the residuals are divided by them; the coefficient standard errors are
always scaled by the reduced chi^2 (scipy's absolute_sigma=False), i.e. they reflect the actual
scatter about the fit, not only the quoted standard errors. A fit returns a plain dict:
coefficient values, ``<name>_se`` standard errors, ``n`` points, ``chi2_red`` and ``weighted``.
"""
import math
import warnings

import numpy as np
from scipy import optimize

STRESS_SPLIT = {          # seed Fig. 2 caption: mu_X/mu_c = b + a K_phi^n
    "mu_h": {"b": 0.0, "n": 1.5},
    "mu_n": {"b": 1.0, "n": 0.5},
    "mu_t": {"b": 0.04, "n": 0.75},
}
ALPHA_GRID = (1e-6, 1e2, 161)   # log grid for the collapse search: lo, hi, points


# ----------------------------------------------------------------------------- helpers
def _arr(x):
    return np.asarray(x, dtype=float).ravel()


def _sigma(sigma, n, weighted=True):
    """Usable standard errors (all finite and > 0) or None (unweighted)."""
    if sigma is None or not weighted:
        return None
    s = _arr(sigma)
    if s.size != n or not np.all(np.isfinite(s)) or np.any(s <= 0):
        return None
    return s


def _select(*arrays):
    """Mask of rows where every given array is finite."""
    m = np.ones(len(arrays[0]), bool)
    for a in arrays:
        if a is not None:
            m &= np.isfinite(_arr(a))
    return m


def _nan_result(names, n, note):
    r = {k: math.nan for k in names}
    r.update({k + "_se": math.nan for k in names})
    r.update(n=int(n), chi2_red=math.nan, weighted=False, note=note)
    return r


def _curve_fit(model, x, y, sigma, p0, names, bounds=(-np.inf, np.inf)):
    """curve_fit wrapper -> result dict (standard errors scaled by reduced chi^2)."""
    n, p = y.size, len(p0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optimize.OptimizeWarning)
        popt, pcov = optimize.curve_fit(model, x, y, p0=p0, sigma=sigma, absolute_sigma=False,
                                        bounds=bounds, maxfev=20000)
    r = (y - model(x, *popt)) / (sigma if sigma is not None else 1.0)
    dof = n - p
    chi2_red = float(np.sum(r ** 2) / dof) if dof > 0 else math.nan
    se = np.sqrt(np.diag(pcov)) if dof > 0 and np.all(np.isfinite(pcov)) else np.full(p, np.nan)
    out = {k: float(v) for k, v in zip(names, popt)}
    out.update({k + "_se": float(s) for k, s in zip(names, se)})
    out.update(n=int(n), chi2_red=chi2_red, weighted=sigma is not None)
    return out


def _linear_sqrt_fit(s, y, w):
    """Weighted least squares y = A + B s (w = 1/sigma^2 or ones) -> (A, B, S=sum w r^2)."""
    sw = np.sqrt(w)
    M = np.column_stack([sw, sw * s])
    coef, *_ = np.linalg.lstsq(M, sw * y, rcond=None)
    r = sw * (y - coef[0] - coef[1] * s)
    return coef[0], coef[1], float(np.sum(r ** 2))


# ----------------------------------------------------------------------------- K
def K(J, I, alpha):
    """K = J + alpha I^2 (seed: Trulsson et al.'s K; K_phi with alpha_phi, K_mu with alpha_mu)."""
    return _arr(J) + alpha * _arr(I) ** 2


# ----------------------------------------------------------------------------- phi, mu
def fit_phi(K, phi, sigma=None, weighted=True):
    """phi = phi_c (1 - a_phi K^(1/2)) -> {phi_c, a_phi, *_se, n, chi2_red, weighted}."""
    K, phi = _arr(K), _arr(phi)
    m = _select(K, phi) & (K >= 0)
    K, phi = K[m], phi[m]
    sig = _sigma(None if sigma is None else _arr(sigma)[m], K.size, weighted)
    if K.size < 3:
        return _nan_result(["phi_c", "a_phi"], K.size, "fewer than 3 points")
    A, B, _ = _linear_sqrt_fit(np.sqrt(K), phi, np.ones_like(K) if sig is None else sig ** -2)
    p0 = [A, -B / A if A else 0.5]
    return _curve_fit(lambda k, pc, a: pc * (1.0 - a * np.sqrt(k)), K, phi, sig, p0,
                      ["phi_c", "a_phi"])


def fit_mu(K, mu, sigma=None, mu_c=None, weighted=True):
    """mu = mu_c (1 + a_mu K^(1/2)); with ``mu_c`` given only a_mu is fitted."""
    K, mu = _arr(K), _arr(mu)
    m = _select(K, mu) & (K >= 0)
    K, mu = K[m], mu[m]
    sig = _sigma(None if sigma is None else _arr(sigma)[m], K.size, weighted)
    if mu_c is None:
        if K.size < 3:
            return _nan_result(["mu_c", "a_mu"], K.size, "fewer than 3 points")
        A, B, _ = _linear_sqrt_fit(np.sqrt(K), mu, np.ones_like(K) if sig is None else sig ** -2)
        p0 = [A, B / A if A else 1.0]
        return _curve_fit(lambda k, mc, a: mc * (1.0 + a * np.sqrt(k)), K, mu, sig, p0,
                          ["mu_c", "a_mu"])
    if K.size < 2 or not np.isfinite(mu_c):
        return _nan_result(["a_mu"], K.size, "fewer than 2 points or no mu_c")
    r = _curve_fit(lambda k, a: mu_c * (1.0 + a * np.sqrt(k)), K, mu, sig, [10.0], ["a_mu"])
    r["mu_c_fixed"] = float(mu_c)
    return r


def collapse_alpha(J, I, y, sigma=None, weighted=True, grid=ALPHA_GRID):
    """alpha minimising the residual of the single fit y = A + B (J + alpha I^2)^(1/2).

    The model is linear in (A, B) for fixed alpha, so each trial alpha is one weighted linear
    least-squares solve. Search: ``grid`` (log-spaced), then a bounded scalar minimisation of
    the residual over log10(alpha) between the neighbours of the best grid point.

    Returns {alpha, alpha_se, residual, at_bound, grid_alpha, grid_residual}; alpha_se is
    from the curvature of the residual in ln(alpha), scaled by the reduced chi^2 with three
    fitted parameters (A, B, alpha).
    """
    J, I, y = _arr(J), _arr(I), _arr(y)
    m = _select(J, I, y)
    J, I, y = J[m], I[m], y[m]
    sig = _sigma(None if sigma is None else _arr(sigma)[m], y.size, weighted)
    w = np.ones_like(y) if sig is None else sig ** -2
    I2 = I ** 2

    def S(log10a):
        return _linear_sqrt_fit(np.sqrt(J + 10.0 ** log10a * I2), y, w)[2]

    lo, hi, npts = grid
    g = np.linspace(math.log10(lo), math.log10(hi), int(npts))
    res = np.array([S(v) for v in g])
    i = int(np.argmin(res))
    a, b = g[max(i - 1, 0)], g[min(i + 1, g.size - 1)]
    opt = optimize.minimize_scalar(S, bounds=(a, b), method="bounded",
                                   options={"xatol": 1e-6})
    best = float(opt.x) if opt.fun <= res[i] else float(g[i])
    Smin = S(best)
    at_bound = i == 0 or i == g.size - 1
    # curvature in u = ln(alpha)
    h = 0.02
    d2 = (S(best + h / math.log(10)) - 2 * Smin + S(best - h / math.log(10))) / h ** 2
    dof = y.size - 3
    s2 = Smin / dof if dof > 0 else math.nan
    alpha = 10.0 ** best
    se_u = math.sqrt(2.0 * s2 / d2) if (d2 > 0 and np.isfinite(s2)) else math.nan
    return {"alpha": alpha, "alpha_se": alpha * se_u, "residual": Smin, "at_bound": bool(at_bound),
            "n": int(y.size), "weighted": sig is not None,
            "grid_alpha": (10.0 ** g).tolist(), "grid_residual": res.tolist()}


# the two laws of a collapse fit: the fit at a fixed alpha, the names of (c, a, alpha), and the
# model of the joint (c, a, ln alpha) fit, x = (J, I^2)
_COLLAPSE_LAWS = {
    "phi": (lambda k, y, s, w: fit_phi(k, y, s, w), ("phi_c", "a_phi", "alpha_phi"),
            lambda x, c, a, la: c * (1 - a * np.sqrt(x[0] + np.exp(la) * x[1]))),
    "mu": (lambda k, y, s, w: fit_mu(k, y, s, weighted=w), ("mu_c", "a_mu", "alpha_mu"),
           lambda x, c, a, la: c * (1 + a * np.sqrt(x[0] + np.exp(la) * x[1]))),
}


def _collapse_fit(J, I, y, sigma, weighted, grid, law):
    """Best-collapse alpha (collapse_alpha), the law's (c, a) at it, and standard errors of
    the joint (c, a, ln alpha) fit started at that optimum (they include the correlation of
    alpha with the other two)."""
    fit, (cn, an, alphan), model = _COLLAPSE_LAWS[law]
    J, I, y = _arr(J), _arr(I), _arr(y)
    m = _select(J, I, y)
    if m.sum() < 4:
        return _nan_result([cn, an, alphan], m.sum(), "fewer than 4 points")
    sig = None if sigma is None else _arr(sigma)
    c = collapse_alpha(J, I, y, sig, weighted, grid)
    alpha = c["alpha"]
    r = fit(K(J, I, alpha), y, sig, weighted)
    r.update({alphan: alpha, alphan + "_se": c["alpha_se"], "at_bound": c["at_bound"],
              "collapse_residual": c["residual"]})
    mm = m if sig is None else m & np.isfinite(sig)
    sj = _sigma(None if sig is None else sig[mm], int(mm.sum()), weighted)
    try:
        jr = _curve_fit(model, np.vstack([J[mm], I[mm] ** 2]), y[mm], sj,
                        [r[cn], r[an], math.log(alpha)], [cn, an, "ln_alpha"])
        r[cn + "_se"], r[an + "_se"] = jr[cn + "_se"], jr[an + "_se"]
        if np.isfinite(jr["ln_alpha_se"]):
            r[alphan + "_se"] = alpha * jr["ln_alpha_se"]
    except (RuntimeError, ValueError):
        pass
    return r


def fit_mu_collapse(J, I, mu, sigma=None, weighted=True, grid=ALPHA_GRID):
    """Best-collapse alpha_mu, then mu = mu_c (1 + a_mu K_mu^(1/2)) at that alpha_mu.

    Returns {mu_c, a_mu, alpha_mu, their _se, n, chi2_red, weighted, at_bound, St_mu}
    (St_mu = 1/alpha_mu, the seed's St^mu_{v->i}).
    """
    r = _collapse_fit(J, I, mu, sigma, weighted, grid, "mu")
    if "note" not in r:
        r["St_mu"] = 1.0 / r["alpha_mu"]
    return r


def fit_phi_collapse(J, I, phi, sigma=None, weighted=True, grid=ALPHA_GRID):
    """alpha_phi fitted, not imposed: the best-collapse alpha, then phi = phi_c (1 - a_phi
    K^(1/2)) at it. Returns {phi_c, a_phi, alpha_phi, their _se, n, chi2_red, at_bound,
    St_phi = 1/alpha_phi}."""
    r = _collapse_fit(J, I, phi, sigma, weighted, grid, "phi")
    if "note" not in r:
        r["St_phi"] = 1.0 / r["alpha_phi"]
    return r


# ----------------------------------------------------------------------------- collapse quality
COLLAPSE_ALPHAS = (0.01, 0.1, 1.0)    # issue 10: the collapse quantified at these alphas


def collapse_scatter(J, I, y, sigma=None, law="phi", alphas=COLLAPSE_ALPHAS, fitted=None,
                     weighted=True):
    """How well one law in K = J + alpha I^2 collapses the data, for each alpha (and the
    fitted one): the law's coefficients refitted at that alpha, then the scatter of the
    normalised data about it, i.e. of 1 - phi/phi_c about a_phi K^(1/2) (law "phi") or of
    mu/mu_c - 1 about a_mu K^(1/2) (law "mu"): rms (unweighted), rel_rms (of the residual
    relative to the law, y/fit - 1, which does not depend on the c of each alpha) and chi2_red
    (weighted)."""
    rows = []
    for alpha, label in [(a, None) for a in alphas] + ([(fitted, "fitted")] if fitted else []):
        if not (alpha and np.isfinite(alpha)):
            continue
        k = K(J, I, alpha)
        if law == "phi":
            f = fit_phi(k, y, sigma, weighted)
            c, a, sign = f["phi_c"], f["a_phi"], -1.0
        else:
            f = fit_mu(k, y, sigma, weighted=weighted)
            c, a, sign = f["mu_c"], f["a_mu"], 1.0
        m = _select(k, y)
        res = sign * (_arr(y)[m] / c - 1.0) - a * np.sqrt(k[m])
        # the same residual relative to the law's value: independent of the law's c, which
        # changes with alpha (the rms above is in units of that alpha's phi_c or mu_c)
        rel = res / (1.0 + sign * a * np.sqrt(k[m]))
        rows.append({"alpha": float(alpha), "label": label, "rms": float(np.sqrt(np.mean(res ** 2))),
                     "rel_rms": float(np.sqrt(np.mean(rel ** 2))),
                     "chi2_red": f["chi2_red"], "c": c, "a": a, "n": int(m.sum())})
    return rows


def alpha_order(J, I, phi, phi_se, mu, mu_se, n_boot=400, seed=1, weighted=True):
    """The seed's finding alpha_mu < alpha_phi, with a confidence: both collapse alphas
    (collapse_alpha) refitted on n_boot resamples of the cases (with replacement, resamples
    with fewer than 4 distinct cases skipped). Returns the fitted alphas, their ratio, the
    fraction of resamples with alpha_mu < alpha_phi and the 16-84 % and 2.5-97.5 %
    intervals of log10(alpha_mu/alpha_phi)."""
    J, I, phi, mu = _arr(J), _arr(I), _arr(phi), _arr(mu)
    phi_se = None if phi_se is None else _arr(phi_se)
    mu_se = None if mu_se is None else _arr(mu_se)
    m = _select(J, I, phi, mu)
    idx = np.flatnonzero(m)
    out = {"n": int(idx.size), "n_boot": 0}
    if idx.size < 4:
        out["note"] = "fewer than 4 points"
        return out
    coarse = (ALPHA_GRID[0], ALPHA_GRID[1], 41)

    def pair(sel, grid):
        a_phi = collapse_alpha(J[sel], I[sel], phi[sel], None if phi_se is None else phi_se[sel],
                               weighted, grid)
        a_mu = collapse_alpha(J[sel], I[sel], mu[sel], None if mu_se is None else mu_se[sel],
                              weighted, grid)
        return a_phi, a_mu

    a_phi, a_mu = pair(idx, ALPHA_GRID)
    out.update(alpha_phi=a_phi["alpha"], alpha_mu=a_mu["alpha"],
               alpha_phi_at_bound=a_phi["at_bound"], alpha_mu_at_bound=a_mu["at_bound"],
               ratio=a_mu["alpha"] / a_phi["alpha"])
    rng = np.random.default_rng(seed)
    logs = []
    for _ in range(n_boot):
        sel = rng.choice(idx, idx.size, replace=True)
        if np.unique(sel).size < 4:
            continue
        bp, bm = pair(sel, coarse)
        logs.append(math.log10(bm["alpha"] / bp["alpha"]))
    logs = np.array(logs)
    out["n_boot"] = int(logs.size)
    if logs.size:
        out["fraction_mu_below_phi"] = float(np.mean(logs < 0))
        out["log10_ratio_68"] = np.percentile(logs, [16, 84]).tolist()
        out["log10_ratio_95"] = np.percentile(logs, [2.5, 97.5]).tolist()
    return out


def trend_in_log(x, y, sigma=None, weighted=True):
    """Weighted straight line y = A + B log10(x): the slope B with its standard error (scaled
    by the reduced chi^2, as the other fits), and whether y rises at every step in x."""
    x, y = _arr(x), _arr(y)
    m = _select(x, y) & (x > 0)
    x, y = x[m], y[m]
    if x.size < 3:
        return {"slope": math.nan, "slope_se": math.nan, "n": int(x.size), "note": "fewer than 3 points"}
    sig = _sigma(None if sigma is None else _arr(sigma)[m], x.size, weighted)
    f = _curve_fit(lambda u, a, b: a + b * u, np.log10(x), y, sig, [float(np.mean(y)), 0.0],
                   ["intercept", "slope"])
    order = np.argsort(x)
    f["rises_at_every_step"] = bool(np.all(np.diff(y[order]) > 0))
    return f


# ----------------------------------------------------------------------------- stress split
def fit_power(K, y, sigma=None, b=0.0, n=0.5, weighted=True):
    """y = b + a K^n with b and n fixed (linear in a) -> {a, a_se, b, n_exp, n, chi2_red}."""
    K, y = _arr(K), _arr(y)
    m = _select(K, y) & (K > 0)
    K, y = K[m], y[m]
    if K.size < 2:
        r = _nan_result(["a"], K.size, "fewer than 2 points")
        r.update(b=b, n_exp=n)
        return r
    sig = _sigma(None if sigma is None else _arr(sigma)[m], K.size, weighted)
    w = np.ones_like(K) if sig is None else sig ** -2
    x = K ** n
    a = float(np.sum(w * x * (y - b)) / np.sum(w * x * x))
    res = y - b - a * x
    dof = K.size - 1
    chi2_red = float(np.sum(w * res ** 2) / dof)
    a_se = math.sqrt(chi2_red / np.sum(w * x * x))
    return {"a": a, "a_se": a_se, "b": b, "n_exp": n, "n": int(K.size), "chi2_red": chi2_red,
            "weighted": sig is not None}


def fit_stress_split(K_phi, comps, mu_c, weighted=True):
    """Seed Fig. 2 fits. ``comps``: name -> (values, stderrs) for mu_h, mu_n, mu_t."""
    out = {}
    for name, spec in STRESS_SPLIT.items():
        if name not in comps:
            continue
        v, s = comps[name]
        v = _arr(v) / mu_c
        s = None if s is None else _arr(s) / mu_c
        out[name] = fit_power(K_phi, v, s, b=spec["b"], n=spec["n"], weighted=weighted)
    return out


# ----------------------------------------------------------------------------- chi
def chi_St_model(St, c):
    x = c * np.asarray(St, float)
    return x / (1.0 + x)


def chi_jamming_model(x):
    s = np.sqrt(np.clip(np.asarray(x, float), 0.0, None))
    return s / (1.0 + s)


def fit_chi_St(St, chi, sigma=None, weighted=True):
    """chi = c St / (1 + c St) (seed Fig. 4a) -> {c, c_se, n, chi2_red, weighted, St_half=1/c}."""
    St, chi = _arr(St), _arr(chi)
    m = _select(St, chi) & (St > 0)
    St, chi = St[m], chi[m]
    if St.size < 2:
        return _nan_result(["c"], St.size, "fewer than 2 points")
    sig = _sigma(None if sigma is None else _arr(sigma)[m], St.size, weighted)
    # start: median of the pointwise inversions c = chi / (St (1 - chi))
    ok = (chi > 0) & (chi < 1)
    c0 = float(np.median(chi[ok] / (St[ok] * (1 - chi[ok])))) if ok.any() else 1.0
    r = _curve_fit(lambda s, lc: chi_St_model(s, np.exp(lc)), St, chi, sig, [math.log(c0)],
                   ["ln_c"])
    c = math.exp(r.pop("ln_c"))
    r["c"], r["c_se"] = c, c * r.pop("ln_c_se")
    r["St_half"] = 1.0 / c
    return r


def fit_chi_jamming(St, phi, phi_c, chi, sigma=None, weighted=True):
    """Seed Fig. 4b: chi against x = St (phi_c - phi)/phi_c.

    Reports how well the parameter-free curve x^(1/2)/(1+x^(1/2)) describes the data (rms of
    chi - model, chi2_red with the standard errors) and, as a check, the prefactor c of
    (c x)^(1/2)/(1 + (c x)^(1/2)) fitted freely (1 for the seed's curve).
    """
    St, phi, chi = _arr(St), _arr(phi), _arr(chi)
    m = _select(St, phi, chi)
    St, phi, chi = St[m], phi[m], chi[m]
    sig = None if sigma is None else _arr(sigma)[m]
    x = St * (phi_c - phi) / phi_c
    if chi.size < 2 or not np.isfinite(phi_c):
        return _nan_result(["c"], chi.size, "fewer than 2 points or no phi_c")
    res = chi - chi_jamming_model(x)
    out = {"rms": float(np.sqrt(np.mean(res ** 2))), "n": int(chi.size)}
    s = _sigma(sig, chi.size, weighted)
    out["chi2_red_model"] = float(np.mean((res / s) ** 2)) if s is not None else math.nan
    pos = x > 0
    if pos.sum() >= 2:
        f = _curve_fit(lambda xx, lc: chi_jamming_model(np.exp(lc) * xx), x[pos], chi[pos],
                       None if s is None else s[pos], [0.0], ["ln_c"])
        out["c"] = math.exp(f["ln_c"])
        out["c_se"] = out["c"] * f["ln_c_se"]
        out["chi2_red"] = f["chi2_red"]
        out["weighted"] = f["weighted"]
    else:
        out.update(c=math.nan, c_se=math.nan, chi2_red=math.nan, weighted=False)
    return out


# ----------------------------------------------------------------------------- sweep
def _groups(values, rel=1e-6):
    """Distinct values (NaN excluded) with a relative tolerance -> list of (value, mask)."""
    v = _arr(values)
    out = []
    for x in np.unique(v[np.isfinite(v)]):
        if out and abs(x - out[-1][0]) <= rel * max(abs(x), 1e-300):
            continue
        out.append((float(x), np.isfinite(v) & (np.abs(v - x) <= rel * max(abs(x), 1e-300))))
    return out


def _col(t, name):
    n = len(t["case"])
    return t.get(name, np.full(n, np.nan))


def analyse_group(t, mask, alpha_phi, weighted=True):
    """All fits for one friction value. ``t``: sweep arrays (table.sweep_arrays)."""
    J, I = _col(t, "J")[mask], _col(t, "I")[mask]
    Kphi = K(J, I, alpha_phi)
    g = {"n_cases": int(mask.sum()), "alpha_phi": alpha_phi}
    g["phi"] = fit_phi(Kphi, _col(t, "phi")[mask], _col(t, "phi_stderr")[mask], weighted)
    g["phi_collapse"] = {k: v for k, v in collapse_alpha(
        J, I, _col(t, "phi")[mask], _col(t, "phi_stderr")[mask], weighted).items()
        if not k.startswith("grid")} if mask.sum() >= 4 else {"alpha": math.nan}
    g["phi_Kphi_fitted"] = fit_phi_collapse(J, I, _col(t, "phi")[mask], _col(t, "phi_stderr")[mask],
                                            weighted)
    mu, mu_se = _col(t, "mu")[mask], _col(t, "mu_stderr")[mask]
    g["mu_Kmu"] = fit_mu_collapse(J, I, mu, mu_se, weighted)
    mu_c = g["mu_Kmu"]["mu_c"]
    g["mu_Kphi"] = fit_mu(Kphi, mu, mu_se, weighted=weighted)
    g["mu_Kphi_by_eta"] = []
    for eta, em in _groups(_col(t, "eta_f")[mask]):
        r = fit_mu(Kphi[em], mu[em], mu_se[em], mu_c=mu_c, weighted=weighted)
        r["eta_f"] = eta
        g["mu_Kphi_by_eta"].append(r)
    comps = {n: (_col(t, n)[mask], _col(t, n + "_stderr")[mask]) for n in STRESS_SPLIT}
    g["stress_split"] = fit_stress_split(Kphi, comps, mu_c, weighted) if np.isfinite(mu_c) else {}
    # the seed's chi, bounded by 1: the sliding fraction n_S/(n_S + n_R) (doc/rheometry.md)
    chi, chi_se = _col(t, "slidingFraction")[mask], _col(t, "slidingFraction_stderr")[mask]
    St = _col(t, "St")[mask]
    g["chi_St"] = fit_chi_St(St, chi, chi_se, weighted)
    g["chi_St_by_eta"] = []
    for eta, em in _groups(_col(t, "eta_f")[mask]):
        r = fit_chi_St(St[em], chi[em], chi_se[em], weighted)
        r["eta_f"] = eta
        g["chi_St_by_eta"].append(r)
    g["chi_jamming"] = fit_chi_jamming(St, _col(t, "phi")[mask], g["phi"]["phi_c"], chi, chi_se,
                                       weighted)
    g["chi_trend_by_eta"] = []
    for eta, em in _groups(_col(t, "eta_f")[mask]):
        r = trend_in_log(St[em], chi[em], chi_se[em], weighted)
        r["eta_f"] = eta
        g["chi_trend_by_eta"].append(r)
    # the collapse quantified (issue 10): scatter about the law at fixed alphas and the fitted
    phi, phi_se = _col(t, "phi")[mask], _col(t, "phi_stderr")[mask]
    g["phi_collapse_scatter"] = collapse_scatter(J, I, phi, phi_se, "phi",
                                                 fitted=g["phi_collapse"].get("alpha"),
                                                 weighted=weighted)
    g["mu_collapse_scatter"] = collapse_scatter(J, I, mu, mu_se, "mu",
                                                fitted=g["mu_Kmu"].get("alpha_mu"), weighted=weighted)
    g["alpha_order"] = alpha_order(J, I, phi, phi_se, mu, mu_se, weighted=weighted)
    return g


def analyse_sweep(t, alpha_phi=None, weighted=True):
    """Fits for every friction value in the sweep.

    ``alpha_phi``: None takes the cases' parameters.alpha_phi (0.1 when absent; a warning if
    they differ within one friction value). Returns {"alpha_phi_override", "weighted",
    "groups": [ {mu_f, n_cases, phi, mu_Kmu, mu_Kphi, ...}, ... ]}.
    """
    out = {"alpha_phi_override": alpha_phi, "weighted": bool(weighted), "groups": []}
    for muf, mask in _groups(_col(t, "mu_f")):
        if alpha_phi is None:
            ap = _col(t, "alpha_phi")[mask]
            ap = ap[np.isfinite(ap)]
            a = float(np.median(ap)) if ap.size else 0.1
            if ap.size and np.ptp(ap) > 1e-12 * abs(a):
                warnings.warn(f"mu_f = {muf:g}: cases differ in alpha_phi; using the median {a:g}")
        else:
            a = float(alpha_phi)
        g = analyse_group(t, mask, a, weighted)
        g["mu_f"] = muf
        out["groups"].append(g)
    return out


# ----------------------------------------------------------------------------- Table I
TABLE_I_COLUMNS = ["mu_f", "phi_c", "phi_c_se", "a_phi", "a_phi_se", "alpha_phi", "mu_c",
                   "mu_c_se", "a_mu", "a_mu_se", "alpha_mu", "alpha_mu_se", "n_cases"]


def table_I(result):
    """Rows of the seed's Table I (one per friction value) from :func:`analyse_sweep`."""
    rows = []
    for g in result["groups"]:
        p, m = g["phi"], g["mu_Kmu"]
        rows.append({"mu_f": g["mu_f"], "phi_c": p["phi_c"], "phi_c_se": p["phi_c_se"],
                     "a_phi": p["a_phi"], "a_phi_se": p["a_phi_se"], "alpha_phi": g["alpha_phi"],
                     "mu_c": m["mu_c"], "mu_c_se": m["mu_c_se"], "a_mu": m["a_mu"],
                     "a_mu_se": m["a_mu_se"], "alpha_mu": m["alpha_mu"],
                     "alpha_mu_se": m["alpha_mu_se"], "n_cases": g["n_cases"]})
    return rows


def fmt_pm(v, se):
    """'0.600 ± 0.004': the standard error to 1 significant digit (2 if it starts with 1)."""
    if v is None or not np.isfinite(v):
        return "–"
    if se is None or not np.isfinite(se) or se <= 0:
        return f"{v:.4g}"
    e = math.floor(math.log10(se))
    digits = 1 if se / 10 ** e >= 2 else 2
    dec = max(0, -(e - digits + 1))
    return f"{v:.{dec}f} ± {se:.{dec}f}"


def table_I_markdown(rows):
    head = ("| μ_f | φ_c | a_φ | α_φ | μ_c | a_μ | α_μ | cases |\n"
            "|---|---|---|---|---|---|---|---|\n")
    lines = []
    for r in rows:
        lines.append("| {:g} | {} | {} | {:g} | {} | {} | {} | {} |".format(
            r["mu_f"], fmt_pm(r["phi_c"], r["phi_c_se"]), fmt_pm(r["a_phi"], r["a_phi_se"]),
            r["alpha_phi"], fmt_pm(r["mu_c"], r["mu_c_se"]), fmt_pm(r["a_mu"], r["a_mu_se"]),
            fmt_pm(r["alpha_mu"], r["alpha_mu_se"]), r["n_cases"]))
    return head + "\n".join(lines) + "\n"


def jsonable(obj):
    """NaN/inf -> None, numpy scalars -> Python, recursively (strict JSON)."""
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj) if np.isfinite(obj) else None
    return obj

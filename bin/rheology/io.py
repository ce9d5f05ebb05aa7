"""Find and read the shear-cell output of suspensionFoam.

Every case writes (doc/postProcessing.md)::

    <case>/postProcessing/rheology/summary.json          steady-window means and standard errors
    <case>/postProcessing/rheology/<startTime>/rheology.dat   time series, one header line

Malformed input raises :class:`RheologyInputError` with a message that names the file and,
where it applies, the missing key.
"""
import json
import math
import os
import warnings

import numpy as np

SUMMARY_RELPATH = os.path.join("postProcessing", "rheology", "summary.json")
RHEOLOGY_DIR_RELPATH = os.path.join("postProcessing", "rheology")
DAT_NAME = "rheology.dat"

# The summary.json contract. Keys marked required must be present; the others are read when
# they are there and are NaN (or the default) otherwise.
PARAMETER_KEYS = ["eta_f", "rho_f", "rho_p", "d", "gammaDot", "P_imposed", "mu_f", "e_dry",
                  "alpha_phi", "Lx", "Lz"]
REQUIRED_PARAMETERS = ["eta_f", "rho_p", "d", "gammaDot", "mu_f"]
WINDOW_KEYS = ["strainStart", "strainEnd", "samples", "transientDetected"]
QUANTITY_KEYS = ["phi", "P", "P_bottom", "P_top", "tau", "mu", "mu_n", "mu_t", "mu_lub", "mu_h",
                 "J", "I", "St", "K_phi", "nRolling", "nSliding", "chi", "strainRate", "gap",
                 "nRollingMM", "nSlidingMM", "chiRatio", "slidingFraction", "chiRatioAll",
                 "slidingFractionAll", "P_wallBottom", "P_wallTop", "wallGap", "Uy_top"]
REQUIRED_QUANTITIES = ["phi", "P", "mu"]
DAT_COLUMNS = ["time", "strain", "phi", "P_bottom", "P_top", "tau", "mu", "mu_n", "mu_t",
               "mu_lub", "mu_h", "J", "I", "St", "K_phi", "nRolling", "nSliding", "chi"]
DEFAULT_ALPHA_PHI = 0.1


class RheologyInputError(Exception):
    """Input that does not follow the summary.json / rheology.dat contract."""


def _num(value, where):
    """float(value); None (JSON null) -> NaN; anything else non-numeric is an error."""
    if value is None:
        return math.nan
    if isinstance(value, bool):
        return float(value)
    try:
        return float(value)
    except (TypeError, ValueError):
        raise RheologyInputError(f"{where}: expected a number, got {value!r}") from None


class Summary:
    """One case's summary.json, validated.

    Attributes: ``path``, ``case``, ``casedir``, ``parameters`` (dict of float),
    ``window`` (dict), ``means`` and ``stderrs`` (dict name -> float; NaN when absent),
    ``quantity_names`` (in file order), ``raw`` (the parsed JSON).
    """

    def __init__(self, path, data):
        self.path = os.path.abspath(path)
        self.raw = data
        if not isinstance(data, dict):
            raise RheologyInputError(f"{path}: top level must be a JSON object")
        for key in ("parameters", "quantities"):
            if key not in data:
                raise RheologyInputError(f"{path}: missing key '{key}'")
            if not isinstance(data[key], dict):
                raise RheologyInputError(f"{path}: '{key}' must be an object")
        # <case>/postProcessing/rheology/summary.json -> <case>
        self.casedir = os.path.dirname(os.path.dirname(os.path.dirname(self.path)))
        self.case = str(data.get("case") or os.path.basename(self.casedir))

        params = data["parameters"]
        for key in REQUIRED_PARAMETERS:
            if key not in params:
                raise RheologyInputError(f"{path}: missing key 'parameters.{key}'")
        self.parameters = {}
        for key, value in params.items():
            if isinstance(value, (int, float)) or value is None:
                self.parameters[key] = _num(value, f"{path}: parameters.{key}")
        for key in PARAMETER_KEYS:
            self.parameters.setdefault(key, math.nan)
        if math.isnan(self.parameters["alpha_phi"]):
            self.parameters["alpha_phi"] = DEFAULT_ALPHA_PHI

        window = data.get("window", {}) or {}
        if not isinstance(window, dict):
            raise RheologyInputError(f"{path}: 'window' must be an object")
        self.window = {}
        for key in WINDOW_KEYS:
            v = window.get(key)
            if key == "transientDetected":
                self.window[key] = bool(v) if v is not None else None
            else:
                self.window[key] = _num(v, f"{path}: window.{key}")

        quantities = data["quantities"]
        for key in REQUIRED_QUANTITIES:
            if key not in quantities:
                raise RheologyInputError(f"{path}: missing key 'quantities.{key}'")
        self.means, self.stderrs, self.quantity_names = {}, {}, []
        for name, entry in quantities.items():
            if isinstance(entry, dict):
                if "mean" not in entry:
                    raise RheologyInputError(f"{path}: missing key 'quantities.{name}.mean'")
                mean = _num(entry["mean"], f"{path}: quantities.{name}.mean")
                se = _num(entry.get("stderr"), f"{path}: quantities.{name}.stderr")
            elif isinstance(entry, (int, float)) or entry is None:   # bare number: mean only
                mean, se = _num(entry, f"{path}: quantities.{name}"), math.nan
            else:
                raise RheologyInputError(
                    f"{path}: quantities.{name} must be {{\"mean\": x, \"stderr\": s}}")
            self.means[name], self.stderrs[name] = mean, se
            self.quantity_names.append(name)
        for name in QUANTITY_KEYS:
            self.means.setdefault(name, math.nan)
            self.stderrs.setdefault(name, math.nan)
        self._fill_derived()

    def _fill_derived(self):
        """J, I, St, K_phi, chi from the parameters and the imposed P (summary.json's P) where
        the file lacks them. The fitted chi is slidingFraction, n_S/(n_S + n_R) of the
        mobile-mobile contacts (doc/rheometry.md); from the mean counts when absent (the
        mobile-mobile ones if there, else all), chiRatio = n_S/n_R likewise; the legacy
        'chi' (n_S/n_R of all contacts) is kept for older files."""
        p, m = self.parameters, self.means
        P = m["P"]
        if math.isnan(m["J"]) and P > 0:
            m["J"] = p["eta_f"] * p["gammaDot"] / P
        if math.isnan(m["I"]) and P > 0:
            m["I"] = p["gammaDot"] * p["d"] / math.sqrt(P / p["rho_p"])
        if math.isnan(m["St"]):
            m["St"] = p["rho_p"] * p["d"] ** 2 * p["gammaDot"] / p["eta_f"]
        if math.isnan(m["K_phi"]):
            m["K_phi"] = m["J"] + p["alpha_phi"] * m["I"] ** 2
        if math.isnan(m["chi"]) and m["nRolling"] > 0:
            m["chi"] = m["nSliding"] / m["nRolling"]
        mm = not (math.isnan(m["nSlidingMM"]) or math.isnan(m["nRollingMM"]))
        S, R = (m["nSlidingMM"], m["nRollingMM"]) if mm else (m["nSliding"], m["nRolling"])
        if math.isnan(m["slidingFraction"]) and S + R > 0:
            m["slidingFraction"] = S / (S + R)
        if math.isnan(m["chiRatio"]) and R > 0:
            m["chiRatio"] = S / R

    def mean(self, name):
        return self.means.get(name, math.nan)

    def stderr(self, name):
        return self.stderrs.get(name, math.nan)


def read_summary(path):
    """Read and validate one summary.json (RheologyInputError if malformed)."""
    try:
        with open(path) as f:
            data = json.load(f)
    except json.JSONDecodeError as e:
        raise RheologyInputError(f"{path}: not valid JSON ({e})") from None
    except OSError as e:
        raise RheologyInputError(f"{path}: cannot read ({e.strerror})") from None
    return Summary(path, data)


def find_summaries(dirs):
    """All .../postProcessing/rheology/summary.json at or below each of ``dirs``, sorted.

    A directory that does not exist is an error; symlinked directories are followed.
    """
    found = set()
    for top in dirs:
        if not os.path.isdir(top):
            raise RheologyInputError(f"{top}: not a directory")
        for root, subdirs, files in os.walk(top, followlinks=True):
            # never descend into time directories of processor trees etc.: cheap filter
            subdirs[:] = [s for s in subdirs if not s.startswith("processor")]
            if "summary.json" in files and root.endswith(RHEOLOGY_DIR_RELPATH):
                found.add(os.path.abspath(os.path.join(root, "summary.json")))
    return sorted(found)


def load_sweep(dirs):
    """Summaries of every case below ``dirs``; RheologyInputError if there is none."""
    paths = find_summaries(dirs)
    if not paths:
        raise RheologyInputError(
            "no postProcessing/rheology/summary.json found below: " + " ".join(map(str, dirs)))
    return [read_summary(p) for p in paths]


def _time_key(name):
    try:
        return float(name)
    except ValueError:
        return None


def find_rheology_dat(casedir):
    """The rheology.dat files of a case, ordered by their numeric start-time directory."""
    base = os.path.join(casedir, RHEOLOGY_DIR_RELPATH)
    if not os.path.isdir(base):
        return []
    entries = []
    for name in os.listdir(base):
        t = _time_key(name)
        f = os.path.join(base, name, DAT_NAME)
        if t is not None and os.path.isfile(f):
            entries.append((t, f))
    entries.sort()
    return [f for _, f in entries]


def _run_history(pieces):
    """The (path, names, data) pieces, in start-time order, that form the present run history.

    A case re-run without removing postProcessing/ keeps the rheology.dat of earlier runs: a
    file from a later start time is then stale, and merging it would splice another run's rows
    into this one. A piece continues the history when it starts no later than the history's
    last row (plus 1.5 sample intervals: a restart starts from a written time that the run
    before it reached) and either its rows agree with the history's at the times both hold
    (a restart continues bit for bit) or, where they disagree or share no time, it was written
    after the history's files (a restart with changed settings). Otherwise it is dropped with a
    warning that names it.
    """
    kept, t_end, newest = [], None, None
    for path, names, data in pieces:
        if data.shape[0] == 0:
            continue
        t = data[:, names.index("time")]
        mtime = os.path.getmtime(path)
        if not kept:
            kept.append((path, names, data))
            t_end, newest = t[-1], mtime
            continue
        hist_t = np.concatenate([d[:, n.index("time")] for _, n, d in kept])
        steps = np.diff(np.unique(hist_t))
        tol = 1.5 * float(np.median(steps)) if steps.size else 0.0
        tol = max(tol, 1e-9 * abs(t_end))
        why = None
        if t[0] > t_end + tol:
            why = (f"it starts at t = {t[0]:g}, after the end of the run history at "
                   f"t = {t_end:g}")
        else:
            agree, common = _rows_agree(kept, names, data)
            if not agree and mtime < newest:
                why = ((f"its rows differ from the run history's at {common} common time(s)"
                        if common else "it shares no sample time with the run history")
                       + " and it is older than the history's files")
        if why:
            warnings.warn(f"{path}: dropped {data.shape[0]} row(s), t = {t[0]:g} .. {t[-1]:g}, "
                          f"as left by an earlier run of the case: {why}")
            continue
        kept.append((path, names, data))
        t_end, newest = t[-1], max(newest, mtime)
    return kept


def _rows_agree(kept, names, data):
    """(rows agree at the common times, number of common times) of a piece and the history."""
    t = data[:, names.index("time")]
    common = 0
    for _, hn, hd in kept:
        ht = hd[:, hn.index("time")]
        idx_h, idx_p = [], []
        for i, x in enumerate(t):
            j = np.flatnonzero(np.isclose(ht, x, rtol=1e-12, atol=0))
            if j.size:
                idx_h.append(j[0])
                idx_p.append(i)
        if not idx_h:
            continue
        common += len(idx_h)
        for n in names:
            if n in hn and not np.allclose(hd[idx_h, hn.index(n)], data[idx_p, names.index(n)],
                                           rtol=1e-9, atol=0, equal_nan=True):
                return False, common
    return common > 0, common


def read_dat_file(path):
    """One rheology.dat -> (column names, 2-D float array).

    The header is the first line starting with '#'. Rows with a different number of fields
    (e.g. the half-written last line of a running case) are skipped with a warning; fields that
    are not numbers become NaN.
    """
    names, rows, skipped = None, [], 0
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                if names is None:
                    names = s.lstrip("#").split()
                continue
            if names is None:
                raise RheologyInputError(f"{path}: data before the '# time strain ...' header line")
            fields = s.split()
            if len(fields) != len(names):
                skipped += 1
                continue
            row = []
            for x in fields:
                try:
                    row.append(float(x))
                except ValueError:
                    row.append(math.nan)
            rows.append(row)
    if names is None:
        raise RheologyInputError(f"{path}: no header line ('# time strain phi ...')")
    if "time" not in names:
        raise RheologyInputError(f"{path}: missing column 'time' in the header")
    if skipped:
        warnings.warn(f"{path}: skipped {skipped} row(s) with a wrong number of fields")
    data = np.array(rows, dtype=float).reshape(-1, len(names))
    return names, data


def load_rheology_dat(casedir, gammaDot=None):
    """The case's time series as a dict column name -> numpy array, restarts merged.

    Files from later start times replace the rows of earlier ones from their first time on
    (OpenFOAM restart convention). Columns missing from one of the files are NaN there;
    unknown columns are kept. Without a 'strain' column, strain = gammaDot * time when
    ``gammaDot`` is given.
    """
    files = find_rheology_dat(casedir)
    if not files:
        raise RheologyInputError(
            f"{casedir}: no {os.path.join(RHEOLOGY_DIR_RELPATH, '<startTime>', DAT_NAME)}")
    pieces, allnames = [], []
    for f in files:
        names, data = read_dat_file(f)
        pieces.append((f, names, data))
    pieces = _run_history(pieces)
    for _, names, _ in pieces:
        allnames += [n for n in names if n not in allnames]
    out = {n: np.empty(0) for n in allnames}
    for _, names, data in pieces:
        if data.shape[0] == 0:
            continue
        t = data[:, names.index("time")]
        keep = out["time"] < t[0] if out["time"].size else np.zeros(0, bool)
        for n in allnames:
            new = data[:, names.index(n)] if n in names else np.full(data.shape[0], math.nan)
            out[n] = np.concatenate([out[n][keep], new])
    if "strain" not in out and gammaDot is not None:
        out["strain"] = gammaDot * out["time"]
    return out

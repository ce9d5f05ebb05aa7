#!/usr/bin/env python3
"""Compare two runs of the same shear cell that differ only in the pressure
solver (GAMG vs FFTPCG, same tolerance): fields at the last time, particle
positions (DEM checkpoint) and the rheology time series.

  comparePressureSolvers.py CASE_A CASE_B [--fields TOL] [--positions TOL_D]
                            [--rheology TOL]

  fields     max |U_A - U_B| / max |U_A| and max |p_A - p_B| / (max p - min p)
  positions  max |x_A - x_B| / d over all particles (d: shearCellDict)
  rheology   every column of rheology.dat: max |a - b| / max(|a|) per column
Prints the numbers, a JSON line, and exits 1 if any exceeds its tolerance.
"""
import argparse, json, os, re, sys

def lastTime(case):
    times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d) and d != "0"]
    return max(times, key=float)

def readInternal(path):
    """internalField of an ASCII OpenFOAM volField -> list of floats/tuples"""
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", text)
    if not m:
        sys.exit(f"{path}: no ASCII nonuniform internalField (writeFormat ascii?)")
    n = int(m.group(2)); body = text[m.end():]
    if m.group(1) == "scalar":
        vals = body.split(None, n)[:n]
        return [float(v) for v in vals]
    vecs = re.findall(r"\(([^()]*)\)", body[: body.find("\n)\n") + 3])[:n]
    return [tuple(float(c) for c in v.split()) for v in vecs]

def positions(case):
    path = os.path.join(case, lastTime(case), "uniform", "suspension", "dem.checkpoint")
    pos = {}
    for line in open(path):
        if line.startswith("p "):
            f = line.split()
            pos[int(f[1])] = tuple(float.fromhex(v) for v in f[4:7])
    return pos

def rheology(case):
    rows = []
    base = os.path.join(case, "postProcessing", "rheology")
    for t in sorted(os.listdir(base), key=lambda s: float(s) if re.fullmatch(r"[0-9.eE+-]+", s) else -1):
        p = os.path.join(base, t, "rheology.dat")
        if os.path.isfile(p):
            rows += [[float(v) for v in l.split()] for l in open(p) if l.strip() and not l.startswith("#")]
    return rows

def diameter(case):
    text = open(os.path.join(case, "system", "shearCellDict")).read()
    return float(re.search(r"^d\s+([0-9.eE+-]+)", text, re.M).group(1))

ap = argparse.ArgumentParser()
ap.add_argument("a"); ap.add_argument("b")
ap.add_argument("--fields", type=float, default=1e-5)
ap.add_argument("--positions", type=float, default=1e-6)
ap.add_argument("--rheology", type=float, default=1e-5)
args = ap.parse_args()

t = lastTime(args.a)
if t != lastTime(args.b):
    sys.exit(f"FAIL: last times differ: {t} vs {lastTime(args.b)}")
Ua = readInternal(os.path.join(args.a, t, "U")); Ub = readInternal(os.path.join(args.b, t, "U"))
pa = readInternal(os.path.join(args.a, t, "p")); pb = readInternal(os.path.join(args.b, t, "p"))
Umax = max(max(abs(c) for c in u) for u in Ua)
dU = max(max(abs(x - y) for x, y in zip(u, v)) for u, v in zip(Ua, Ub)) / Umax
prange = max(pa) - min(pa)
# p up to a constant: both runs fix it at pRefCell, but compare the
# fluctuation about the mean so that a reference in a solid cell is fair
ma = sum(pa) / len(pa); mb = sum(pb) / len(pb)
dp = max(abs((x - ma) - (y - mb)) for x, y in zip(pa, pb)) / prange

d = diameter(args.a)
xa, xb = positions(args.a), positions(args.b)
if xa.keys() != xb.keys():
    sys.exit("FAIL: different particle sets")
dx = max(max(abs(u - v) for u, v in zip(xa[i], xb[i])) for i in xa) / d

ra, rb = rheology(args.a), rheology(args.b)
if len(ra) != len(rb) or not ra:
    sys.exit(f"FAIL: rheology rows {len(ra)} vs {len(rb)}")
worst = 0.0
for c in range(1, len(ra[0])):
    scale = max(abs(r[c]) for r in ra)
    if scale > 0:
        worst = max(worst, max(abs(r[c] - s[c]) for r, s in zip(ra, rb)) / scale)

result = {"time": float(t), "maxRelativeDifferenceU": dU, "maxRelativeDifferenceP": dp,
          "maxPositionDifferenceOverD": dx, "maxRelativeDifferenceRheology": worst,
          "rheologyRows": len(ra)}
print(json.dumps(result))
ok = True
for name, val, tol in [("U", dU, args.fields), ("p", dp, args.fields),
                       ("positions/d", dx, args.positions), ("rheology", worst, args.rheology)]:
    good = val <= tol
    ok &= good
    print(f"{'PASS' if good else 'FAIL'} {name}: {val:.3e} (tolerance {tol:g})")
sys.exit(0 if ok else 1)

#!/usr/bin/python3
"""Checks of the top-wall watch of the shear-cell rheometry (see runTopWall)."""
import json
import math
import os
import re
import sys

import numpy as np

case, rc = sys.argv[1], int(sys.argv[2])
fail = []
log = open(os.path.join(case, "log.suspensionFoam")).read()

# 1. the warning (within the cut-off) comes first, then the stop at contact
iw = log.find("within the lubrication cut-off")
ie = log.find("the top plate touches the top wall")
print(f"exit status {rc}; warning at char {iw}, error at char {ie}")
if rc == 0 or iw < 0 or ie < 0 or not iw < ie or "FOAM FATAL ERROR" not in log[iw:]:
    fail.append("expected a warning, then a FatalError at contact and a non-zero exit")

path = os.path.join(case, "postProcessing/rheology/0/rheology.dat")
header = open(path).readline().split()[1:]
data = np.loadtxt(path, ndmin=2)
c = {k: data[:, i] for i, k in enumerate(header)}
n = len(c["time"])
summary = json.load(open(os.path.join(case, "postProcessing/rheology/summary.json")))
tw, q, par = summary["topWall"], summary["quantities"], summary["parameters"]
print(f"{n} samples; topWall {tw}")

# 2. summary.json flags the window; the last sample touches
# the law: decimal, the shortest text that reads back to the same double (hex in older logs)
law = re.search(r"lubrication=reynolds\(([^)]*)\)", log).group(1)
coeff = dict(kv.split("=", 1) for kv in law.split(","))
cutoff, eta, zeta_min = (float.fromhex(x) if "0x" in x else float(x)
                         for x in (coeff["cutoff"], coeff["etaF"], coeff["zetaMin"]))
# cutoffRadius 0.6667 of the tutorial: relative to the mean radius of the mobile spheres, which
# shearCellSetup makes exactly d/2 (the plates, 1.3 d, do not count)
if not math.isclose(cutoff, 0.6667 * 0.5 * summary["parameters"]["d"], rel_tol=1e-12):
    fail.append(f"lubrication cut-off {cutoff} != cutoffRadius 0.6667 x d/2")
if not (tw["flagged"] and tw["windowSamplesTouching"] >= 1 and tw["minGap"] <= 0
        and math.isclose(tw["cutoff"], cutoff, rel_tol=1e-9) and c["wallGap"][-1] <= 0):
    fail.append("summary.json topWall not flagged / no touching sample")

# 3. no wall force on the top plate while it is beyond the cut-off (no contact, no lubrication)
far = c["wallGap"] > cutoff
if not far[0] or np.any(c["P_wallTop"][far] != 0):
    fail.append("wall force on the top plate beyond the cut-off")
# the bottom plate is fixed in y (zero normal velocity: no wall lubrication) and clear of contact
if np.any(c["P_wallBottom"] != 0):
    fail.append("wall force on the bottom plate")
if not all(math.isfinite(q[k]["mean"]) for k in ("P_bottom", "P_top", "P_wallTop")):
    fail.append("P_bottom, P_top or P_wallTop missing in summary.json")

# 4. inside the cut-off the wall force is the Reynolds lubrication of the 16 plate spheres
#    (radius R) on the wall (R* = R; B17 eq. 9): F = 16 x 6 pi eta R^2 U_y / zeta. The
#    sample is the mean over the step's DEM sub-steps, and the plate approaches the wall at
#    U_y = -d zeta/dt, so the step mean of U_y/zeta is ln(zeta_start/zeta_end)/dt, whatever
#    U_y does within the step: A P_wallTop_i = 16 x 6 pi eta R^2 ln(zeta_(i-1)/zeta_i)/dt
#    (zeta > zeta_min throughout). The sub-step mean is a Riemann sum of that integral: its
#    relative error is at most |ln(zeta_(i-1)/zeta_i)|/N for N sub-steps per step
#    (dt_DEM = Tc/substepsPerCollision), + 1e-3 for the end-of-step rounding. With the implicit
#    lubrication (doc/dem.md) a sub-step's force is the resistance times the velocities after
#    its two backward-Euler half steps, which differ from the drift velocity that moves the gap
#    by the half-step kick of the other forces (load, contacts, fluid): at least 1.5 % allowed.
d, Dp, A = par["d"], 1.3 * par["d"], par["Lx"] * par["Lz"]
R = 0.5 * Dp
dt = c["time"][1] - c["time"][0]
props = os.path.join(case, "constant/suspensionProperties")
def entry(key):
    out = os.popen(f"foamDictionary -entry {key} -value {props}").read().split()
    return float(out[0])
nsub = math.ceil(dt / (entry("contactLaw/damping/Tc") / entry("dem/substepsPerCollision")) - 1e-9)
checked = 0
for i in range(1, n):
    z0, z1 = c["wallGap"][i - 1], c["wallGap"][i]
    if zeta_min < z1 and zeta_min < z0 < cutoff:
        dln = math.log(z0 / z1)
        law = 16 * 6 * math.pi * eta * R * R * dln / dt / A
        checked += 1
        tol = max(abs(dln) / nsub + 1e-3, 0.015)
        if not abs(c["P_wallTop"][i] - law) <= tol * abs(law):
            fail.append(f"sample {i}: P_wallTop {c['P_wallTop'][i]:.6g} != Reynolds {law:.6g} Pa "
                        f"(tolerance {tol:.2%})")
print(f"Reynolds wall lubrication checked on {checked} samples ({nsub} DEM sub-steps per step)")
if checked < 10:
    fail.append(f"only {checked} samples inside the cut-off to check")

# 5. the plate's momentum balance over the samples inside the cut-off: M dU_y = dt A sum
#    (P_top - P_wallTop - P), P_top the suspension's force only (no gravity: rho_p = rho_f).
#    The only mismatch is the velocity-Verlet end term (half a DEM sub-step of force);
#    a wall force left in P_top or dropped would miss by the wall's whole impulse.
M = 16 * par["rho_p"] * math.pi / 6 * Dp ** 3
inside = np.nonzero(~far)[0]
a, b = inside[0] - 1, n - 2                                # up to the last step before contact
lhs = M * (c["Uy_top"][b] - c["Uy_top"][a])
rhs = dt * A * np.sum(c["P_top"][a + 1:b + 1] - c["P_wallTop"][a + 1:b + 1] - par["P_imposed"])
wall = dt * A * np.sum(c["P_wallTop"][a + 1:b + 1])
print(f"momentum balance, samples {a}..{b}: M dU = {lhs:.4e}, impulse = {rhs:.4e} N s "
      f"(wall's impulse {wall:.4e})")
if not abs(lhs - rhs) < 0.05 * wall:
    fail.append(f"momentum balance of the top plate: {lhs} != {rhs}")

for f in fail:
    print("FAIL:", f)
print("PASS" if not fail else f"{len(fail)} failures")
sys.exit(1 if fail else 0)

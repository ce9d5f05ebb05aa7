#!/usr/bin/python3
"""setupPoint.py ETA_RATIO ST STRAIN CASE: tutorials/shearCell set up as the sweep sets up one
point (tutorials/sweeps/viscousInertial/runSweep.py make_case, mu_f = 0.15) for STRAIN strain
units, not run. Writes CASE/point.json for collect.py."""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.environ["SUSPENSIONFOAM_DIR"], "tutorials", "sweeps", "viscousInertial"))
import runSweep as sweep  # noqa: E402

eta_ratio, st, strain, case = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
mu_f = 0.15
# this benchmark's points (sessions 3-5): I = 0.1, but K_phi = I^2 (1/St + 0.1) at most 0.1
inertial = min(0.1, (0.1 / (1 / st + sweep.ALPHA_PHI)) ** 0.5)
k_phi = inertial ** 2 * (1 / st + sweep.ALPHA_PHI)
eta, gamma_dot, pressure, dt, steps = sweep.point_setup(eta_ratio, st, k_phi, strain)
phi_start = sweep.make_case(case, eta_ratio, st, k_phi, mu_f, strain)
sweep.foam_set(case, "writeInterval", steps, "system/controlDict")
with open(os.path.join(case, "point.json"), "w") as f:
    json.dump({"St": st, "etaRatio": eta_ratio, "deltaT": dt, "steps": steps, "strain": strain,
               "P": pressure, "gammaDot": gamma_dot, "phiStart": phi_start}, f)
print(f"{case}: St {st:g}, eta_f {eta:g} Pa s, dt {dt:.3g} s, {steps} steps")

#!/usr/bin/python3
"""Sphere decaying in fluid at rest -> validation.json, decay.png (see Allrun).

usage: evaluate.py densityRatio tauP largeStep [required]
required: comma-separated checks that set the exit code (accuracy, monotone,
momentum; default all); the others are still written, with their pass flag.
The accuracy is checked at the large step's times (multiples of largeStep),
the decay at every step written, the start-up sub-steps included.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.environ["SUSPENSIONFOAM_DIR"], "bin", "pylib"))
import numpy as np  # noqa: E402
from foamFields import read_series  # noqa: E402
import validation  # noqa: E402

ratio, tauP, dtL = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
required = sys.argv[4].split(",") if len(sys.argv) > 4 else ["accuracy", "monotone", "momentum"]
u0, d, L = 1e-4, 0.01, 0.04


def series(case):
    cols, s = read_series(os.path.join(case, "postProcessing/particleSeries/particle_0.dat"))
    return s[:, 0], s[:, cols.index("u_x")] / u0


tR, uR = series("reference")
tL, uL = series("largeStep")
# the reference at the large step's times (linear between its small steps);
# the start-up sub-steps of the first step (startUpSubSteps) fall between
onStep = np.abs(tL / dtL - np.round(tL / dtL)) < 1e-6
uRatL = np.interp(tL, tR, uR)
err = np.where(onStep, np.abs(uL - uRatL), 0.0)
# momentum of the periodic box: sphere and fluid end at m_p u0/(m_p + m_f)
Vp = math.pi * d**3 / 6
uEnd = ratio * Vp / (ratio * Vp + (L**3 - Vp))
increase = np.max(np.diff(np.concatenate([[1.0], uL])))
nSub = int(np.argmax(onStep)) if onStep.any() else 0

records = [
    validation.upper_bound(
        "max |u_large - u_reference|/u0 at the large steps", err.max(), 0.03,
        note=f"rho_p/rho_f = {ratio:g}, large step {dtL / tauP:.3g} tau_p (the first in "
             f"{nSub + 1} start-up sub-steps), reference {(tR[1] - tR[0]) / tauP:.3g} tau_p; "
             f"worst at t = {tL[err.argmax()] / tauP:.3g} tau_p"),
    validation.upper_bound("largest increase of u/u0 between steps, start-up sub-steps included "
                           "(monotone decay)", increase, 1e-4),
    validation.check("final u/u0 of the large step vs the box's momentum balance m_p u0/(m_p + m_f)",
                     uL[-1], uEnd, 0.1,
                     note=f"reference run ends at {uR[-1]:.4g} (still decaying where rho_p/rho_f = 1)"),
]
for rec, name in zip(records, ["accuracy", "monotone", "momentum"]):
    rec["check"] = name
    rec["required"] = name in required

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(tR / tauP, uR, "-", label="explicit, small step")
    ax.plot(tL / tauP, uL, "o-", label="semi-implicit, large step")
    ax.axhline(uEnd, color="0.6", ls=":", label="momentum balance")
    ax.set_xlabel("t / tau_p")
    ax.set_ylabel("u / u0")
    ax.set_title(f"sphere decay, rho_p/rho_f = {ratio:g}")
    ax.legend()
    fig.tight_layout()
    fig.savefig("decay.png", dpi=100)
except ImportError:
    pass

for t, a, b, on in zip(tL / tauP, uL, uRatL, onStep):
    print(f"t/tau_p {t:8.3f}  large {a: .5f}  reference {b: .5f}{'' if on else '  (start-up sub-step)'}")
validation.write("validation.json", records)
failed = [r["check"] for r in records if r["required"] and not r["pass"]]
if failed:
    print("required checks failed:", ", ".join(failed))
sys.exit(1 if failed else 0)

#!/usr/bin/python3
"""ten Cate settling sphere -> validation.json, settlingVelocity.png."""
import os
import sys

sys.path.insert(0, os.path.join(os.environ["SUSPENSIONFOAM_DIR"], "bin", "pylib"))
import numpy as np  # noqa: E402
from foamFields import read_series  # noqa: E402
import validation  # noqa: E402

dOverH, tol = float(sys.argv[1]), float(sys.argv[2])
u_ref = 0.0360          # ten Cate et al. 2002, Re = 1.5: maximum settling velocity [m/s]
cols, s = read_series("postProcessing/particleSeries/particle_0.dat")
t, uy, y = s[:, 0], -s[:, cols.index("u_y")], s[:, cols.index("pos_y")]
records = [validation.check(f"maximum settling velocity [m/s], D/h = {dOverH:g}",
                            uy.max(), u_ref, tol,
                            note=f"at t = {t[np.argmax(uy)]:.3f} s, centre {y[np.argmax(uy)] * 1e3:.1f} mm above the bottom")]

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
fig, ax = plt.subplots(figsize=(5, 3.5))
ax.plot(t, uy, label=f"suspensionFoam, D/h = {dOverH:g}")
ax.axhline(u_ref, color="k", ls="--", label="ten Cate et al. 2002: max 0.0360 m/s")
ax.axhspan((1 - tol) * u_ref, (1 + tol) * u_ref, color="k", alpha=0.1, label=f"tolerance {tol:.0%}")
ax.set_ylim(0, 1.15 * u_ref)
ax.set_xlabel("t [s]")
ax.set_ylabel("settling velocity [m/s]")
ax.legend(loc="lower right", fontsize=8)
fig.tight_layout()
fig.savefig("settlingVelocity.png", dpi=120)

sys.exit(0 if validation.write("validation.json", records) else 1)

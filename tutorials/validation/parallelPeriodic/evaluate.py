#!/usr/bin/python3
"""Serial vs parallel trajectories -> validation.json (see Allrun).
   evaluate.py [TRAJECTORY_TOLERANCE]   (positions and velocities, default 1e-8)"""
import os
import sys

sys.path.insert(0, os.path.join(os.environ["SUSPENSIONFOAM_DIR"], "bin", "pylib"))
import numpy as np  # noqa: E402
from foamFields import read_series  # noqa: E402
import validation  # noqa: E402

trajectoryTolerance = float(sys.argv[1]) if len(sys.argv) > 1 else 1e-8
records = []
for pid in (0, 1):
    name = f"postProcessing/particleSeries/particle_{pid}.dat"
    cols, a = read_series(os.path.join("serial", name))
    _, b = read_series(os.path.join("parallel", name))
    if a.shape != b.shape:
        print(f"FAIL: {name}: serial {a.shape} vs parallel {b.shape}")
        sys.exit(1)
    moved = np.linalg.norm(a[-1, 1:4] - a[0, 1:4])
    # The trajectory (position, velocity) must match to the tolerance (1e-8
    # by default); spin and force are smaller, noisier quantities (the linear
    # solvers converge to 1e-14 along different paths on 1 and 2 ranks): 1e-6.
    for group, tol in (("pos", trajectoryTolerance), ("u", trajectoryTolerance),
                       ("omega", 1e-6), ("Fh", 1e-6)):
        idx = [cols.index(f"{group}_{c}") for c in "xyz"]
        scale = np.max(np.abs(a[:, idx]))
        err = np.max(np.abs(a[:, idx] - b[:, idx])) / scale
        records.append(validation.upper_bound(
            f"particle {pid}: max |{group}_parallel - {group}_serial| / max|{group}|", err, tol,
            note=f"{len(a)} steps, moved {moved:.3g} m"))
sys.exit(0 if validation.write("validation.json", records) else 1)

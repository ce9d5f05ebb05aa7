#!/bin/bash
#------------------------------------------------------------------------------
# Which decomposition for a particle-laden shear cell: suspensionFoam's time
# per step on 2 ranks on the paper's cell at d/h = 8 (80 x 85 x 80 = 544,000
# cells, 773 + 98 spheres, the tutorial's FFTPCG pressure solver), split in
# x, (2 1 1), against y slabs, (1 2 1). Ny = 85 is odd, so the FFT solver
# redistributes the planes in both: the difference is where the particles
# are. In y slabs one rank holds the bottom plate and the lower half of the
# packing, the other the upper half, the top plate and the fluid above it;
# in x every rank holds a share of each.
#
# Both start from the same developed flow (WARM steps from rest, serial, then
# STEPS timed steps); time per step = mean CPU time of rank 0 over the timed
# steps after the first (ExecutionTime; Open MPI busy-waits, so waiting at a
# reduction is counted). REPS repetitions (default 4), the two back to back,
# alternating which goes first; the median of the per-repetition ratios.
# CASE=paper runs the paper's own mesh instead (200 x 212 x 200 = 8.48 M
# cells, d/h = 20, the tutorial's deltaT; defaults STEPS 3, WARM 3, REPS 1:
# blockMesh needs about 10 GB and a step about 10 s). There N_y = 212 is
# even, so (1 2 1) are whole planes and the FFT solver does not
# redistribute them, while (2 1 1) costs two more all-to-alls per FFT solve.
# Writes results.json (CASE=paper: results_paper.json).
#   [CASE=paperD8] [REPS=4] ./run.sh [STEPS [WARM]]   (defaults 12 and 20)
#------------------------------------------------------------------------------
set -eo pipefail
cd "$(dirname "$0")"
here=$(pwd -P)
. "$here/../../etc/bashrc"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
caseName=${CASE:-paperD8}
case "$caseName" in
    paperD8) steps=${1:-12}; warm=${2:-20}; reps=${REPS:-4}; results=results.json ;;
    paper) steps=${1:-3}; warm=${2:-3}; reps=${REPS:-1}; results=results_paper.json ;;
    *) echo "run.sh: unknown CASE '$caseName' (paperD8 paper)" >&2; exit 2 ;;
esac
work="$here/work"
rm -rf "$work"; mkdir -p "$work"
loadBefore=$(cut -d' ' -f1-3 /proc/loadavg)

base="$work/base"
. "$here/../paperCellD8.sh"
( if [ "$caseName" = paperD8 ]
  then
      dt=6e-5
      setUpPaperCellD8 "$base" $dt "$warm" "$warm"
  else
      cp -r "$SUSPENSIONFOAM_DIR/tutorials/shearCellPaper" "$base"
      cd "$base"
      ./Allclean > /dev/null
      dt=$(foamDictionary -entry deltaT -value system/controlDict | sed 's|//.*||')
      foamDictionary -entry endTime -set "$(awk "BEGIN{print $warm*$dt}")" system/controlDict > /dev/null
      foamDictionary -entry writeInterval -set "$warm" system/controlDict > /dev/null
      foamDictionary -entry functions -remove system/controlDict > /dev/null
      cp -r 0.orig 0
      shearCellSetup > log.shearCellSetup 2>&1
      blockMesh > log.blockMesh 2>&1
  fi
  cd "$base"
  suspensionFoam > log.warmUp 2>&1
  rm -rf 0
  foamDictionary -entry endTime -set "$(awk "BEGIN{print ($warm + $steps + 1)*$dt}")" system/controlDict > /dev/null
  foamDictionary -entry writeInterval -set 100000 system/controlDict > /dev/null ) \
    || { echo "warm-up failed: see $base/log.*"; exit 1; }
echo "warm-up: $warm steps done"

for rep in $(seq 1 "$reps")
do
    order="x y"
    [ $((rep % 2)) = 0 ] && order="y x"
    for split in $order
    do
        run="$work/${split}_r$rep"
        cp -r "$base" "$run"
        ( cd "$run"
          n3="(2 1 1)"; [ "$split" = y ] && n3="(1 2 1)"
          foamDictionary -entry numberOfSubdomains -set 2 system/decomposeParDict > /dev/null
          foamDictionary -entry method -set simple system/decomposeParDict > /dev/null
          foamDictionary -entry coeffs -set "{ n $n3; }" system/decomposeParDict > /dev/null
          decomposePar > log.decomposePar 2>&1
          mpirun -np 2 suspensionFoam -parallel < /dev/null > log.run 2>&1
          rm -rf processor* ) || { echo "$split r$rep failed: see $run/log.run"; exit 1; }
        echo "repetition $rep, $split: done"
    done
done
loadAfter=$(cut -d' ' -f1-3 /proc/loadavg)

/usr/bin/python3 - "$work" "$reps" "$loadBefore" "$loadAfter" "$caseName" "$results" <<'PY'
import json, os, re, statistics, sys
work, reps, caseName, results = sys.argv[1], int(sys.argv[2]), sys.argv[5], sys.argv[6]
def measure(log):
    text = open(log).read()
    t = [float(x) for x in re.findall(r"^ExecutionTime = ([0-9.eE+-]+) s", text, re.M)]
    stages = text[text.rfind("Wall time per step"):text.rfind("End")]
    g = re.search(r"min ([0-9.eE+-]+) mean ([0-9.eE+-]+) max ([0-9.eE+-]+) s over", stages)
    return {"secondsPerStep": (t[-1] - t[0]) / (len(t) - 1), "timedSteps": len(t) - 1,
            "stages": {m.group(1).strip(): float(m.group(2))
                       for m in re.finditer(r"^\s+([a-zA-Z][^:]+): ([0-9.eE+-]+) s/step", stages, re.M)},
            "geometryCpuMinMax": [float(g.group(1)), float(g.group(3))]}
rows = []
for r in range(1, reps + 1):
    x = measure(os.path.join(work, f"x_r{r}", "log.run"))
    y = measure(os.path.join(work, f"y_r{r}", "log.run"))
    rows.append({"x": x, "y": y, "ratioYoverX": y["secondsPerStep"] / x["secondsPerStep"]})
    print(f"repetition {r}: (2 1 1) {x['secondsPerStep']:.3f} s/step, (1 2 1) {y['secondsPerStep']:.3f} s/step, "
          f"ratio {rows[-1]['ratioYoverX']:.3f}")
out = {"case": ("tutorials/shearCellPaper at d/h = 8" if caseName == "paperD8" else "tutorials/shearCellPaper")
               + ", 2 ranks, decomposePar simple, FFTPCG",
       "cells": int(re.search(r"nCells:\s+(\d+)", open(os.path.join(work, "base", "log.blockMesh")).read()).group(1)),
       "x": {"simpleCoeffsN": "(2 1 1)", "secondsPerStep": statistics.median(r["x"]["secondsPerStep"] for r in rows)},
       "y": {"simpleCoeffsN": "(1 2 1)", "secondsPerStep": statistics.median(r["y"]["secondsPerStep"] for r in rows)},
       "ratioYoverX": statistics.median(r["ratioYoverX"] for r in rows),
       "repetitions": rows,
       "measure": "mean CPU time per step of rank 0 over the timed steps after the first (ExecutionTime), "
                  "median over repetitions; ratio: median of per-repetition ratios",
       "machine": {"cores": os.cpu_count(), "loadAverageBefore": sys.argv[3].split(),
                   "loadAverageAfter": sys.argv[4].split()}}
print(f"median: (2 1 1) {out['x']['secondsPerStep']:.3f} s/step, (1 2 1) {out['y']['secondsPerStep']:.3f} s/step, "
      f"ratio (1 2 1)/(2 1 1) {out['ratioYoverX']:.3f}")
json.dump(out, open(os.path.join(os.path.dirname(work), results), "w"), indent=1)
PY

#!/bin/bash
#------------------------------------------------------------------------------
# Immersed-boundary overhead on the shear-cell mesh: seconds per fluid time
# step of suspensionFoam (871 + 98 spheres, d/h = 8, 80 x 85 x 80 cells)
# against plain pimpleFoam on the same case (same mesh, schemes, solvers,
# tolerances, boundary conditions; no constant/suspensionProperties),
# serially and on 2 ranks.
#
# Both solvers start from the same developed flow: suspensionFoam first runs
# WARM steps from rest (the start-up solves from a fluid at rest are not
# representative), and every timed run continues from that state (U, p,
# wall velocities; suspensionFoam also its particle restart state). The
# time per step is the mean CPU time over the STEPS timed steps after the
# first one. The runs are repeated REPS times (default 5), the two solvers
# back to back in each repetition (alternating which goes first), and the
# median of the per-repetition ratios is reported (this VM's speed drifts
# by up to 25 % between minutes, so one run of each is no comparison).
# Second estimate, robust to bursts of host load within a run: the median
# of the timed steps' wall times (function object stepTimer, to the
# microsecond, in both solvers), their ratio per repetition and the median
# of those. Writes results.json and the stage breakdown that suspensionFoam
# prints at the end.
#
# Same pressure solver in both (the tutorial's fvSolution, FFTPCG; its
# controlDict loads libfftPoisson for pimpleFoam too), and the same memory
# allocator settings: suspensionFoam keeps large blocks on the heap
# (keepFreedMemory.H, mallopt); pimpleFoam gets the same through glibc's
# environment variables, so the ratio is the particles' cost alone.
#   REPS=5 ITERS_U=2 ITERS_P=1 ITERS_PFINAL=4 ./run.sh [STEPS [WARM]]
#   (defaults; STEPS 12, WARM 20; ITERS_U=0: tolerance-driven iterations)
#------------------------------------------------------------------------------
set -eo pipefail
cd "$(dirname "$0")"
here=$(pwd -P)
. "$here/../../etc/bashrc"
steps=${1:-12}
warm=${2:-20}
reps=${REPS:-5}
dt=6e-5
work="$here/work"
rm -rf "$work"; mkdir -p "$work"

# The paper's cell at d/h = 8, developed over WARM steps
base="$work/base"
. "$here/../paperCellD8.sh"
( setUpPaperCellD8 "$base" $dt "$warm" "$warm"
  cd "$base"
  suspensionFoam > log.warmUp 2>&1
  rm -rf 0
  foamDictionary -entry endTime -set "$(awk "BEGIN{print ($warm + $steps + 1)*$dt}")" system/controlDict > /dev/null
  foamDictionary -entry writeInterval -set 100000 system/controlDict > /dev/null
  # per-step wall and CPU time to the microsecond, in both solvers
  foamDictionary -entry functions -add "{}" system/controlDict > /dev/null
  foamDictionary -entry functions/stepTime \
      -add "{ type stepTimer; libs (suspensionFunctionObjects); }" system/controlDict > /dev/null
  # Equal linear-solver work in both: without the particles pimpleFoam's
  # momentum residuals are larger (3 BiCGStab iterations per component
  # against suspensionFoam's 1 on this flow), so the tolerances alone would
  # time two different amounts of solver work. The timed runs do
  # ITERS_U iterations per U component and ITERS_P + ITERS_PFINAL FFTPCG
  # iterations per step in both (ITERS_U=0 keeps the tolerances).
  # fixIterations SOLVER N: minIter = maxIter = N for fvSolution's solvers/SOLVER
  fixIterations() {
      for k in minIter maxIter
      do foamDictionary -entry "solvers/$1/$k" -add "$2" system/fvSolution > /dev/null; done
  }
  if [ "${ITERS_U:-2}" != 0 ]
  then
      fixIterations '"(U|UFinal)"' "${ITERS_U:-2}"
      fixIterations p "${ITERS_P:-1}"
      fixIterations pFinal "${ITERS_PFINAL:-4}"
  fi ) \
    || { echo "warm-up failed: see $base/log.*"; exit 1; }
echo "warm-up: $warm steps done"

for rep in $(seq 1 "$reps")
do
  for np in 1 2
  do
    # ABBA: the solver that runs first alternates between repetitions
    order="pimpleFoam suspensionFoam"
    [ $((rep % 2)) = 0 ] && order="suspensionFoam pimpleFoam"
    for solver in $order
    do
        run="$work/${solver}_np${np}_r$rep"
        cp -r "$base" "$run"
        ( cd "$run"
          # pimpleFoam: the same flow field and wall velocities, no particles
          [ "$solver" = pimpleFoam ] && rm constant/suspensionProperties
          # glibc: no mmap for large blocks, no trimming (= keepFreedMemory.H)
          export MALLOC_MMAP_MAX_=0 MALLOC_TRIM_THRESHOLD_=18446744073709551615
          if [ "$np" = 1 ]
          then
              $solver > log.run 2>&1
          else
              foamDictionary -entry numberOfSubdomains -set 2 system/decomposeParDict > /dev/null
              foamDictionary -entry method -set simple system/decomposeParDict > /dev/null
              foamDictionary -entry coeffs -set "{ n (2 1 1); }" system/decomposeParDict > /dev/null
              decomposePar > log.decomposePar 2>&1
              mpirun -x MALLOC_MMAP_MAX_ -x MALLOC_TRIM_THRESHOLD_ -np 2 $solver -parallel < /dev/null > log.run 2>&1
          fi
          rm -rf processor* 0.00* ) || { echo "$solver np$np failed: see $run/log.run"; exit 1; }
        echo "repetition $rep, $solver np$np: done"
    done
  done
done

/usr/bin/python3 - "$work" "$reps" <<'PY'
import json, os, re, statistics, sys
work = sys.argv[1]
def per_step(log):
    # ExecutionTime is CPU time in clock ticks (10 ms): a single step's difference is quantised
    # to 3 % of a 2-rank step, so the mean over the steps after the first (set-up) is taken
    t = [float(x) for x in re.findall(r"^ExecutionTime = ([0-9.eE+-]+) s", open(log).read(), re.M)]
    return (t[-1] - t[0]) / (len(t) - 1), len(t) - 1
def median_step(log):
    # stepTimer's wall time per step, the first timed step (set-up) left out
    d = os.path.join(os.path.dirname(log), "postProcessing", "stepTime")
    rows = [l.split() for t in os.listdir(d) for l in open(os.path.join(d, t, "stepTimer.dat"))
            if l.strip() and not l.startswith("#")]
    return statistics.median(float(r[1]) for r in rows[1:])
def p_iterations(log):
    return sum(int(n) for n in re.findall(r"Solving for p, .*No Iterations (\d+)", open(log).read()))
cells = int(re.search(r"nCells:\s+(\d+)", open(os.path.join(work, "base", "log.blockMesh")).read()).group(1))
particles = sum(1 for l in open(os.path.join(work, "base", "constant", "shearCellParticles"))
                if l.strip() and not l.startswith("#"))
runs = {}
for np_ in (1, 2):
    key = "serial" if np_ == 1 else "np2"
    reps = []
    for rep in range(1, int(sys.argv[2]) + 1):
        case = {sv: os.path.join(work, f"{sv}_np{np_}_r{rep}", "log.run") for sv in ("pimpleFoam", "suspensionFoam")}
        p, n1 = per_step(case["pimpleFoam"])
        s, n2 = per_step(case["suspensionFoam"])
        pm, sm = median_step(case["pimpleFoam"]), median_step(case["suspensionFoam"])
        reps.append({"pimpleFoam": p, "suspensionFoam": s, "ratio": s / p, "timedSteps": min(n1, n2),
                     "medianStepWall": {"pimpleFoam": pm, "suspensionFoam": sm, "ratio": sm / pm},
                     "pressureIterations": {sv: p_iterations(case[sv]) for sv in case}, "log": case["suspensionFoam"]})
    p = statistics.median(r["pimpleFoam"] for r in reps)
    s = statistics.median(r["suspensionFoam"] for r in reps)
    ratio = statistics.median(r["ratio"] for r in reps)
    ratioMedianStep = statistics.median(r["medianStepWall"]["ratio"] for r in reps)
    runs[key] = {"pimpleFoam": p, "suspensionFoam": s, "ratio": ratio,
                 "ratioPerRepetition": [r["ratio"] for r in reps],
                 "ratioMedianStep": ratioMedianStep,
                 "ratioMedianStepPerRepetition": [r["medianStepWall"]["ratio"] for r in reps],
                 "timedSteps": reps[0]["timedSteps"],
                 "pressureIterations": reps[0]["pressureIterations"],
                 "repetitions": [{k: v for k, v in r.items() if k != "log"} for r in reps]}
    each = ", ".join("%.3f" % r["ratio"] for r in reps)
    print(f"{key}: pimpleFoam {p:.3f} s/step, suspensionFoam {s:.3f} s/step (medians), ratio {ratio:.3f} "
          f"(per repetition: {each})")
    each = ", ".join("%.3f" % r["medianStepWall"]["ratio"] for r in reps)
    print(f"{key}: median step's wall time, ratio {ratioMedianStep:.3f} (per repetition: {each})")
    # stage breakdown of the repetition with the median suspensionFoam step
    mid = sorted(reps, key=lambda r: r["suspensionFoam"])[len(reps) // 2]
    log = open(mid["log"]).read()
    stages = log[log.rfind("Wall time per step"):log.rfind("End")]
    runs[key]["suspensionFoamStages"] = {
        m.group(1).strip(): float(m.group(2))
        for m in re.finditer(r"^\s+([a-zA-Z][^:]+): ([0-9.eE+-]+) s/step", stages, re.M)}
    g = re.search(r"min ([0-9.eE+-]+) mean ([0-9.eE+-]+) max ([0-9.eE+-]+) s over", stages)
    if g:
        runs[key]["geometryCpuSecondsPerStepMax"] = float(g.group(3))
    print("  suspensionFoam " + stages.strip().replace("\n", "\n  "))
pSolver = re.search(r"^\s*p\s*\{\s*solver\s+(\w+)", open(os.path.join(work, "base", "system", "fvSolution")).read(), re.M)
iters = os.environ.get("ITERS_U", "2")
out = {"cells": cells, "particles": particles, "runs": runs,
       "fixedIterations": None if iters == "0" else {"U": int(iters), "p": int(os.environ.get("ITERS_P", "1")),
                                                    "pFinal": int(os.environ.get("ITERS_PFINAL", "4"))},
       "pressureSolver": pSolver.group(1) if pSolver else None,
       "allocator": "glibc, no mmap for large blocks, no trimming, in both solvers",
       "loadAverage": open("/proc/loadavg").read().split()[:3]}
json.dump(out, open(os.path.join(os.path.dirname(work), "results.json"), "w"), indent=1)
print(json.dumps(out, indent=1))
PY

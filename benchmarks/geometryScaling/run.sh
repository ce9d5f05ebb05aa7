#!/bin/bash
#------------------------------------------------------------------------------
# Rank-local particle geometry: the CPU time per rank of the immersed
# boundary's particle loop (cover search, solid fractions, target field,
# immersedBoundary::update) on the paper's cell at d/h = 8 (80 x 85 x 80 =
# 544,000 cells, 773 + 98 spheres), at 1, 2, 4 and 8 ranks, for each
# decomposition of DECOMPOSITIONS (decomposePar simple):
#   xz  the homogeneous x-z plane split as evenly as possible: (2 1 1),
#       (2 1 2), (4 1 2), ... (the plates and the empty space above the top
#       plate are shared by all ranks; the FFT solver redistributes)
#   y   y slabs (1 N 1): the FFT solver's own layout, but the bottom plate,
#       the top plate and the fluid above it fall on different ranks
#   x, z  slabs in x or z
# More ranks than cores are fine: the solver measures the stage as the
# rank's thread CPU time, not wall time, and prints min, mean and max over
# the ranks at the end of the run, without the first step (which calibrates
# the level-set radius of every particle size once; its largest per-rank
# cost is reported too). Oversubscribed CPU times scatter by about 10 %, so
# every configuration runs REPS times (the serial run too, alternating) and
# the median of the busiest rank's time is used:
#   efficiency(N) = t(1) / (N max_ranks t(N))      target >= 0.7
# Every run starts from the same packing at rest and makes STEPS steps.
# Writes results.json.
#   [DECOMPOSITIONS="xz y"] [REPS=3] ./run.sh [STEPS [RANKS]]
#                                    (defaults 11 and "1 2 4 8")
#------------------------------------------------------------------------------
set -eo pipefail
cd "$(dirname "$0")"
here=$(pwd -P)
. "$here/../../etc/bashrc"
. "$SUSPENSIONFOAM_DIR/bin/tools/RunFunctions"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
steps=${1:-11}
rankCounts=${2:-"1 2 4 8"}
decompositions=${DECOMPOSITIONS:-"xz y"}
reps=${REPS:-3}
dt=6e-5
work="$here/work"
rm -rf "$work"; mkdir -p "$work"
loadBefore=$(cut -d' ' -f1-3 /proc/loadavg)

base="$work/base"
. "$here/../paperCellD8.sh"
setUpPaperCellD8 "$base" $dt "$steps" 100000 || { echo "set-up failed: see $base/log.*"; exit 1; }

# simpleCoeffs n of decomposition $1 on $2 ranks
splitFor()
{
    local n=$2
    case "$1" in
        x) echo "($n 1 1)" ;;
        y) echo "(1 $n 1)" ;;
        z) echo "(1 1 $n)" ;;
        xz) xzSplit "$n" ;;     # bin/tools/RunFunctions
        *) echo "unknown decomposition '$1' (x y z xz)" >&2; return 1 ;;
    esac
}

runOne()   # DIR RANKS DECOMPOSITION
{
    local run="$1" n="$2"
    cp -r "$base" "$run"
    ( cd "$run"
      if [ "$n" = 1 ]
      then
          suspensionFoam > log.run 2>&1
      else
          foamDictionary -entry numberOfSubdomains -set "$n" system/decomposeParDict > /dev/null
          foamDictionary -entry method -set simple system/decomposeParDict > /dev/null
          foamDictionary -entry coeffs -set "{ n $(splitFor "$3" "$n"); }" system/decomposeParDict > /dev/null
          decomposePar > log.decomposePar 2>&1
          mpirun -np "$n" suspensionFoam -parallel < /dev/null > log.run 2>&1
      fi
      rm -rf processor* [1-9]* 0.[0-9]* ) || { echo "np $n ($3) failed: see $run/log.run"; exit 1; }
    echo "$(basename "$run"): $(grep '^Particle geometry CPU' "$run/log.run" | sed 's/.*: min/min/')"
}

# repetition r runs the configurations forwards for odd r, backwards for even r
configs="np1"
for dec in $decompositions; do for n in $rankCounts; do [ "$n" = 1 ] || configs="$configs ${dec}_np$n"; done; done
for r in $(seq 1 "$reps")
do
    order=$configs
    [ $((r % 2)) = 0 ] && order=$(echo $configs | tr ' ' '\n' | tac | tr '\n' ' ')
    for c in $order
    do
        if [ "$c" = np1 ]; then runOne "$work/np1_rep$r" 1 serial
        else runOne "$work/${c}_rep$r" "${c##*_np}" "${c%_np*}"; fi
    done
done
loadAfter=$(cut -d' ' -f1-3 /proc/loadavg)

splits=""
for dec in $decompositions; do for n in $rankCounts; do splits="$splits $dec:$n:$(splitFor "$dec" "$n" | tr -d "()" | tr " " ,)"; done; done

/usr/bin/python3 - "$work" "$steps" "$reps" "$loadBefore" "$loadAfter" "$(nproc)" "$rankCounts" "$splits" <<'PY'
import json, os, re, statistics, sys
work, steps, reps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
loadBefore, loadAfter, cores = sys.argv[4].split(), sys.argv[5].split(), int(sys.argv[6])
counts = [int(n) for n in sys.argv[7].split()]
splits = {}
for s in sys.argv[8].split():
    dec, n, split = s.split(":")
    splits[(dec, int(n))] = split
pattern = re.compile(r"^Particle geometry CPU time per step and rank .*?: min ([0-9.eE+-]+) "
                     r"mean ([0-9.eE+-]+) max ([0-9.eE+-]+) s over (\d+) ranks; "
                     r"first step max ([0-9.eE+-]+) s", re.M)

def measure(name, n):
    reps_ = []
    for r in range(1, reps + 1):
        m = pattern.search(open(os.path.join(work, f"{name}_rep{r}", "log.run")).read())
        lo, mean, hi, ranks, first = (float(x) for x in m.groups())
        assert int(ranks) == n
        reps_.append({"min": lo, "mean": mean, "max": hi, "firstStepMax": first})
    return {"ranks": n, "repetitions": reps_,
            "cpuSecondsPerStep": {k: statistics.median(x[k] for x in reps_) for k in ("min", "mean", "max")}}

serial = measure("np1", 1)
t1 = serial["cpuSecondsPerStep"]["max"]
out = {"case": "tutorials/shearCellPaper at d/h = 8, decomposePar simple", "steps": steps,
       "repetitions": reps, "serial": serial, "decompositions": []}
for dec in sorted({d for d, _ in splits}, key=lambda d: (d != "xz", d)):
    runs = []
    for n in counts:
        r = serial if n == 1 else measure(f"{dec}_np{n}", n)
        r = dict(r, simpleCoeffsN="(" + splits[(dec, n)].replace(",", " ") + ")")
        r["efficiency"] = t1 / (n * r["cpuSecondsPerStep"]["max"])
        r["efficiencyOfMean"] = t1 / (n * r["cpuSecondsPerStep"]["mean"])
        r["efficiencyPerRepetition"] = [s["max"] / (n * x["max"])
                                        for s, x in zip(serial["repetitions"], r["repetitions"])]
        r["pass"] = r["efficiency"] >= 0.7
        runs.append(r)
        print(f"{dec:>2} np {n} {r['simpleCoeffsN']}: max {r['cpuSecondsPerStep']['max']:.4f} s/step per rank, "
              f"efficiency {r['efficiency']:.2f} (of the mean {r['efficiencyOfMean']:.2f}; "
              "per repetition against its own serial run " +
              ", ".join("%.2f" % e for e in r["efficiencyPerRepetition"]) + ")")
    out["decompositions"].append({"name": dec, "runs": runs})
out["cells"] = int(re.search(r"nCells:\s+(\d+)", open(os.path.join(work, "base", "log.blockMesh")).read()).group(1))
out["measure"] = ("thread CPU time of immersedBoundary::update's particle loop per step and rank, steps 2..STEPS; "
                  "median over the repetitions; efficiency = t(1)/(N max_ranks t(N)) from the medians, target >= 0.7; "
                  "efficiencyPerRepetition: each repetition against the serial run of the same repetition")
out["machine"] = {"cores": cores, "loadAverageBefore": loadBefore, "loadAverageAfter": loadAfter,
                  "note": "more ranks than cores: CPU time per rank, not wall time"}
json.dump(out, open(os.path.join(os.path.dirname(work), "results.json"), "w"), indent=1)
PY

#!/bin/bash
#------------------------------------------------------------------------------
# The viscous regime at the flow's time step: tutorials/shearCell set up as
# the sweep sets a point (tutorials/sweeps/viscousInertial/runSweep.py:
# deltaT from Courant 0.45 at the plates only, nCorrectors 3 above the
# viscous number 10, Tc = 1 % of the shear time) at St = 0.01, 0.1, 1
# (eta_f = 1000 x water) and St = 10 (eta_f = 10 x water), STRAIN strain
# units each, one after the other on an otherwise idle machine. Writes
# results.json:
#   {"points": [{"St", "etaRatio", "deltaT", "stepsPerStrain",
#                "secondsPerStrain", "stable", "maxOverlapOverD",
#                "PbottomOverP"}, ...]}
# secondsPerStrain is the solver's wall time over the strain units run;
# PbottomOverP (PtopOverP, phi, UyTopOverGammaDotD: the top plate's rise) the mean over the
# second half of the run; phiStart the packing's phi at the start;
# maxOverlapOverD the largest overlap of the run (the solver's log);
# stable: exit 0, no NaN in rheology.dat; steadyWindow: the rheometry's
# summary.json (its steady window, means with standard errors, and whether
# the top plate reached the top wall).
#   ./run.sh [STRAIN] [JOBS]   (default 3 strain units, 1 point at a time;
#                               JOBS points at once shares the cores, so the
#                               seconds per strain are then not idle timings)
#   POINTS="1000:0.1 1000:1" RESULTS=long.json ./run.sh 100
#                              (some of the points, ETA_RATIO:ST, written to
#                               RESULTS instead of results.json)
#------------------------------------------------------------------------------
set -eo pipefail
cd "$(dirname "$0")"
here=$(pwd -P)
. "$here/../../etc/bashrc"
strain=${1:-3}
jobs=${2:-1}
work="$here/work"
rm -rf "$work"; mkdir -p "$work"

points=${POINTS:-"1000:0.01 1000:0.1 1000:1 10:10"}
results=${RESULTS:-results.json}
for p in $points
do
    eta=${p%%:*}; st=${p##*:}
    case="$work/eta${eta}_St${st}"
    /usr/bin/python3 "$here/setupPoint.py" "$eta" "$st" "$strain" "$case"
    ( cd "$case" && rm -rf 0 && cp -r 0.orig 0 && blockMesh > log.blockMesh 2>&1 )
    # a failing (unstable) point is a result, not an error of this script
    # the 1-minute load average before and after (other jobs on the machine skew secondsPerStrain)
    ( set +e; cd "$case"; cut -d' ' -f1 /proc/loadavg > loadAverage
      /usr/bin/time -f "%e" -o wallTime suspensionFoam > log.suspensionFoam 2>&1
      echo $? > exitCode; cut -d' ' -f1 /proc/loadavg >> loadAverage ) &
    # at most JOBS points at once
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 5; done
done
wait
/usr/bin/python3 "$here/collect.py" "$work" "$strain" > "$here/$results"
cat "$here/$results"

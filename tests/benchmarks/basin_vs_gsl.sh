#!/bin/bash
# The 256 x 256 basin map of n = 3 (the basic data set at Omega = Eq. 35; X_10 and V_10 over
# [-3, 3]^2, the other X_i0 = 0.25; at most 300 periods a cell, each stopping once its attractor
# is identified) as chainlab-cli basins on 2 threads, beside the same cells on GSL rk8pd
# (peers/basins_gsl.c: the same tolerances, threads and stopping rule by the points alone, as
# chainlab-cli basins --recurrence-radius 0 --extrapolation-tolerance 0) on every STRIDE-th
# cell of each axis, its time scaled by STRIDE^2. GAMMA scales the damping (0.02: the basic
# set, whose slowest free mode decays as e^{-0.0024 tau}, so that hardly a cell settles within
# 300 periods by its points alone; 0.1: most cells settle and stop early).
#
#   tests/benchmarks/basin_vs_gsl.sh BUILD_DIR     (GAMMA=0.02 STRIDE=8 by default; CELLS=15
#                                                   for a 16 x 16 trial of the script)
set -euo pipefail
build=${1:?usage: basin_vs_gsl.sh BUILD_DIR}
gamma=${GAMMA:-0.02}
stride=${STRIDE:-8}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
gcc -O2 -pthread -o "$work/basins_gsl" "$here/peers/basins_gsl.c" -lgsl -lgslcblas -lm
step=$(echo "6 / ${CELLS:-255}" | bc -l)
# Wall and CPU seconds of a command (the machine may be shared: CPU / 2 is the unshared wall).
# timed OUT COMMAND...: COMMAND's stdout into OUT, "wall cpu" on stdout.
timed() {
    local out=$1
    shift
    /usr/bin/time -f "%e %U %S" -o "$work/time" "$@" > "$out"
    awk '{print $1, $2 + $3}' "$work/time"
}
basins() {
    timed /dev/null "$build/app/chainlab-cli" basins --set chain.uniform.gamma="$gamma" \
        --x "X0.1:-3:3:$step" --y "V0.1:-3:3:$step" --threads 2 --quiet "$@" 2>/dev/null
}
read -r wall cpu < <(basins --json "$work/basins.json")
read -r extra_wall extra_cpu < <(basins --recurrence-radius 0 --json "$work/extrapolated.json")
read -r strict_wall strict_cpu < <(basins --recurrence-radius 0 --extrapolation-tolerance 0 \
    --json "$work/strict.json")
read -r gsl_wall gsl_cpu < <(timed "$work/gsl.out" "$work/basins_gsl" "$gamma" "$stride" 2)
scale=$((stride * stride))
classes() {
    python3 -c "
import json
j = json.load(open('$1'))
print(', '.join('%s %d' % (a['label'], a['cells']) for a in j['attractors']))"
}
printf '| 256 x 256 basins, n = 3, gamma %s, 2 threads | wall s | CPU s |\n|---|---|---|\n' "$gamma"
printf '| chainlab-cli basins (recurrence 0.5, extrapolation 1e-3) | %.2f | %.2f |\n' "$wall" \
    "$cpu"
printf '| chainlab-cli basins --recurrence-radius 0 (extrapolation only) | %.2f | %.2f |\n' \
    "$extra_wall" "$extra_cpu"
printf '| chainlab-cli basins --recurrence-radius 0 --extrapolation-tolerance 0 | %.2f | %.2f |\n' \
    "$strict_wall" "$strict_cpu"
printf '| GSL rk8pd, points alone, every %d-th cell x %d | %.2f | %.2f |\n' "$stride" "$scale" \
    "$(echo "$gsl_wall * $scale" | bc -l)" "$(echo "$gsl_cpu * $scale" | bc -l)"
echo "ChainLab classes: $(classes "$work/basins.json")"
echo "ChainLab classes, extrapolation only: $(classes "$work/extrapolated.json")"
echo "ChainLab classes, points alone: $(classes "$work/strict.json")"
echo "GSL subsample, points alone: $(cut -f3- "$work/gsl.out")"

#!/bin/bash
# The 256 x 256 basin map of n = 3 (the basic data set at Omega = Eq. 35; X_10 and V_10 over
# [-3, 3]^2, the other X_i0 = 0.25; at most 300 periods a cell, each stopping once its attractor
# is identified) as chainlab-cli basins on 2 threads, beside the same cells on GSL rk8pd
# (peers/basins_gsl.c: the same tolerances, stopping rule and threads) on every STRIDE-th cell of
# each axis, its time scaled by STRIDE^2. GAMMA scales the damping (0.02: the basic set, whose
# slowest free mode decays as e^{-0.0024 tau}, so that hardly a cell settles within 300 periods;
# 0.1: most cells settle and stop early).
#
#   tests/benchmarks/basin_vs_gsl.sh BUILD_DIR     (GAMMA=0.02 STRIDE=8 by default)
set -euo pipefail
build=${1:?usage: basin_vs_gsl.sh BUILD_DIR}
gamma=${GAMMA:-0.02}
stride=${STRIDE:-8}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
gcc -O2 -pthread -o "$work/basins_gsl" "$here/peers/basins_gsl.c" -lgsl -lgslcblas -lm
step=$(echo "6 / 255" | bc -l)
start=$(date +%s.%N)
"$build/app/chainlab-cli" basins --set chain.uniform.gamma="$gamma" --x "X0.1:-3:3:$step" \
    --y "V0.1:-3:3:$step" --threads 2 --quiet --json "$work/basins.json" 2>/dev/null
chainlab=$(echo "$(date +%s.%N) - $start" | bc)
"$work/basins_gsl" "$gamma" "$stride" 2 > "$work/gsl.out"
gsl_sub=$(awk -F'\t' '{sub("wall_s ", "", $2); print $2}' "$work/gsl.out")
gsl=$(echo "$gsl_sub * $stride * $stride" | bc -l)
cells=$(python3 -c "import json; j = json.load(open('$work/basins.json')); print(len(j['cells']['id']))")
summary=$(python3 -c "
import json
j = json.load(open('$work/basins.json'))
print(', '.join('%s %d' % (a['label'], a['cells']) for a in j['attractors']))")
printf '| 256 x 256 basins, n = 3, gamma %s | wall s (2 threads) |\n|---|---|\n' "$gamma"
printf '| chainlab-cli basins (%s cells) | %.2f |\n' "$cells" "$chainlab"
printf '| GSL rk8pd, every %d-th cell, x %d | %.2f (%.3f measured) |\n' "$stride" \
    "$((stride * stride))" "$gsl" "$gsl_sub"
echo "ChainLab classes: $summary"
echo "GSL subsample: $(cut -f3- "$work/gsl.out")"

#!/bin/bash
# The 400-value bifurcation diagram of BM_BifurcationN3 (n = 3, 300 periods per value, both
# directions, one per core) side by side with the same loop on GSL rk8pd (peers/bifurcation_gsl.c),
# alternating ROUNDS times in one run: ChainLab in-process (bifurcation_benchmarks), ChainLab as a
# whole process (chainlab-cli bifurcation writing its CSV), GSL (best of 3 inside the program).
# Also prints the last up-branch section point of both, which must agree to the tolerances.
#
#   tests/benchmarks/bifurcation_vs_gsl.sh BUILD_DIR        (ROUNDS=3 by default)
set -euo pipefail
build=${1:?usage: bifurcation_vs_gsl.sh BUILD_DIR}
rounds=${ROUNDS:-3}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
gcc -O2 -pthread -o "$work/bifurcation_gsl" "$here/peers/bifurcation_gsl.c" -lgsl -lgslcblas -lm
cli=(bifurcation --param Omega --from 1.5 --to 2.4975 --step 0.0025 --direction both
     --oscillators 1,2,3 --transient-periods 200 --periods 100 --threads 2)
best() { sort -g | head -1; }
: > "$work/bench" ; : > "$work/process" ; : > "$work/gsl"
for ((r = 0; r < rounds; r++)); do
    "$build/tests/benchmarks/bifurcation_benchmarks" --benchmark_filter='BM_BifurcationN3/400' \
        --benchmark_format=csv 2>/dev/null | awk -F, '/BM_BifurcationN3\/400/ {print $3 / 1000}' \
        >> "$work/bench"
    start=$(date +%s.%N)
    "$build/app/chainlab-cli" "${cli[@]}" --csv "$work/bif.csv" 2>/dev/null
    echo "$(date +%s.%N) - $start" | bc >> "$work/process"
    "$work/bifurcation_gsl" 400 3 > "$work/gsl.out"
    awk '{print $3}' "$work/gsl.out" >> "$work/gsl"
done
gsl=$(best < "$work/gsl")
printf '| ChainLab / GSL rk8pd | wall s (best of %d) | / GSL |\n|---|---|---|\n' "$rounds"
for kind in bench process; do
    t=$(best < "$work/$kind")
    printf '| chainlab %s | %.3f | %.2f |\n' "$kind" "$t" "$(echo "$t / $gsl" | bc -l)"
done
printf '| gsl rk8pd | %.3f | 1.00 |\n' "$gsl"
echo "GSL last up point (Omega 2.4975), X1 X2 X3: $(cut -f4 "$work/gsl.out" | cut -d' ' -f2-)"
echo "ChainLab last up point:                      $(awk -F, '$1 == 2.4975 && $2 == "up"' \
    "$work/bif.csv" | awk -F, '{x[$3] = $4} END {print x[1], x[2], x[3]}')"

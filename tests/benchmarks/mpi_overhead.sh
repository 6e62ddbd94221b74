#!/bin/bash
# The MPI overhead: a 128 × 128 map of n = 3 (α, Ω ∈ [0.1, 3], τ_end = 300) as one process with
# 2 threads and under `mpirun -np 2` (one thread per rank) on the same cores, alternating ROUNDS
# times in one run; both write the same CSV (checked). Also prints what docs/mpi-scaling.md's
# model takes: the mean cost of a cell and the bytes a cell's result takes on the wire.
#
#   tests/benchmarks/mpi_overhead.sh BUILD_DIR        (ROUNDS=3 by default)
set -euo pipefail
build=${1:?usage: mpi_overhead.sh BUILD_DIR}
rounds=${ROUNDS:-3}
cli=$(realpath "$build")/app/chainlab-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
step=$(echo "2.9 / 127" | bc -l)
map=(map --x "alpha:0.1:3:$step" --y "Omega:0.1:3:$step" --set run.tau_end=300 --oscillators 3)
best() { sort -g | head -1; }
wall() { local start; start=$(date +%s.%N); "$@" 2>/dev/null; echo "$(date +%s.%N) - $start" | bc; }
: > "$work/threads"; : > "$work/mpi"
for ((r = 0; r < rounds; r++)); do
    wall "$cli" "${map[@]}" --threads 2 --csv "$work/threads.csv" --json "$work/threads.json" \
        >> "$work/threads"
    wall mpirun -np 2 "$cli" "${map[@]}" --csv "$work/mpi.csv" >> "$work/mpi"
done
cmp -s "$work/threads.csv" "$work/mpi.csv" || { echo "the CSVs differ" >&2; exit 1; }
cells=$(($(wc -l < "$work/threads.csv") - 1))
threads=$(best < "$work/threads"); mpi=$(best < "$work/mpi")
printf '| 128 × 128 map, n = 3, 2 cores | wall s (best of %d) | / threaded |\n|---|---|---|\n' \
    "$rounds"
printf '| one process, 2 threads | %.3f | 1.00 |\n' "$threads"
printf '| mpirun -np 2, 1 thread each | %.3f | %.3f |\n' "$mpi" "$(echo "$mpi / $threads" | bc -l)"
# A cell's payload is its JSON object, as in the result file (whitespace aside).
bytes=$(python3 -c "import json,sys; c=json.load(open(sys.argv[1]))['cells']; \
print(sum(len(json.dumps(x, separators=(',', ':'))) for x in c) / len(c))" "$work/threads.json")
printf 'cells %d, mean cell cost %.3f ms (2 cores), mean result %.0f bytes per cell\n' \
    "$cells" "$(echo "$threads * 2000 / $cells" | bc -l)" "$bytes"

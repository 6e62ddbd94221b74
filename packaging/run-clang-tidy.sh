#!/usr/bin/env bash
# Runs clang-tidy (the repository's .clang-tidy) on core/ with a build directory's
# compile_commands.json. Exit status 1 when there is any warning.
# Usage: packaging/run-clang-tidy.sh [BUILD_DIR] [FILE...]   (default: build/release, all of core/src)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
shift || true
if [[ ! -f $build/compile_commands.json ]]; then
  echo "run-clang-tidy.sh: no $build/compile_commands.json (configure that build first)" >&2
  exit 2
fi
if [[ $# -gt 0 ]]; then files=("$@"); else files=(core/src/*.cpp); fi
tidy=$(command -v clang-tidy-14 || command -v clang-tidy)
jobs=$(nproc)
# GCC's flags in the database: clang-tidy (clang 14) needs to be told to ignore unknown ones.
log=$(mktemp)
trap 'rm -f "$log"' EXIT
printf '%s\n' "${files[@]}" |
  xargs -P "$jobs" -I{} "$tidy" -p "$build" --quiet --extra-arg=-Wno-unknown-warning-option \
    --extra-arg=-Wno-unused-command-line-argument {} >"$log" 2>/dev/null || true
if grep -E ': (warning|error): ' "$log" >/dev/null; then
  cat "$log"
  echo "run-clang-tidy.sh: $(grep -cE ': (warning|error): ' "$log") findings" >&2
  exit 1
fi
echo "run-clang-tidy.sh: ${#files[@]} files clean"

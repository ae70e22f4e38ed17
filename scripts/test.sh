#!/usr/bin/env bash
# Installs missing packages, checks formatting, builds with warnings as errors and runs every
# test; then builds the address+undefined sanitizer preset and runs the unit tests under it
# (the long scenario tests, label "scenario", run in the release build only); then builds the
# libFuzzer targets with clang and runs each for a fixed number of inputs (TIREWEAR_SKIP_FUZZ=1
# skips that stage, TIREWEAR_FUZZ_RUNS sets the number).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
jobs=$(nproc)

echo "== the repository stands alone (no outside paths or nicknames)"
scripts/check_standalone.sh

echo "== clang-format check"
files=$(git ls-files '*.h' '*.cc' 2>/dev/null || find src apps bench -name '*.h' -o -name '*.cc')
clang-format --dry-run --Werror $files

echo "== release build (warnings as errors) and all tests"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs"

if [ "${TIREWEAR_SKIP_CLONE:-0}" != "1" ]; then
  # A plain clone with nothing beside it builds and passes its own tests (the tests that need
  # the external data directory skip there, saying so).
  echo "== fresh clone in an empty directory: release build and ctest"
  clone_root=$(mktemp -d)
  trap 'rm -rf "$clone_root"' EXIT
  git clone --quiet . "$clone_root/tirewear"
  # install_deps.sh there gives the clone its own node_modules (the report's libraries, npm ci
  # from the lockfile); the Debian packages are there already.
  (cd "$clone_root/tirewear" && scripts/install_deps.sh && cmake --preset release >/dev/null &&
    cmake --build --preset release -j "$jobs" >/dev/null && ctest --preset release -j "$jobs")
fi

if [ "${TIREWEAR_SKIP_ASAN:-0}" != "1" ]; then
  echo "== address+undefined sanitizer build, unit tests"
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j "$jobs"
  ctest --preset asan -j "$jobs" -LE "scenario|known_gap"
fi
if [ "${TIREWEAR_SKIP_FUZZ:-0}" != "1" ]; then
  # libFuzzer on the readers (README "Fuzzing"): clang build with address+undefined (clang's
  # undefined includes float-cast-overflow), each target a fixed number of runs from a fixed
  # seed over its committed corpus, so the stage cannot flake. Any crash, leak or sanitizer
  # report makes libFuzzer exit non-zero and fails the script. New inputs go to a scratch
  # corpus (the first directory), never into fuzz/corpus/.
  fuzz_runs=${TIREWEAR_FUZZ_RUNS:-10000}
  echo "== fuzz: clang libFuzzer build, each reader target -seed=1 -runs=$fuzz_runs"
  fuzz_start=$(date +%s)
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz -j "$jobs"
  fuzz_work=$(mktemp -d)
  for target in scenario sweep vehicle trace road tir; do
    mkdir -p "$fuzz_work/$target"
    if ! build/fuzz/fuzz_$target -seed=1 -runs="$fuzz_runs" -max_len=8192 -timeout=60 \
      -rss_limit_mb=2560 -print_final_stats=1 -artifact_prefix="$fuzz_work/$target-" \
      "$fuzz_work/$target" "fuzz/corpus/$target" >"$fuzz_work/$target.log" 2>&1; then
      tail -n 60 "$fuzz_work/$target.log"
      echo "fuzz target $target failed; its log and crashing input are in $fuzz_work"
      exit 1
    fi
    grep -E "^stat::number_of_executed_units|^Done" "$fuzz_work/$target.log" | tr '\n' ' '
    echo "($target)"
  done
  rm -rf "$fuzz_work"
  echo "fuzz stage: $(($(date +%s) - fuzz_start)) s including the build"
fi
echo "== all tests passed"

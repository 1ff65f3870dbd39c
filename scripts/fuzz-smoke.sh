#!/usr/bin/env bash
# The fuzz smoke run (docs/fuzzing.md): builds the two libFuzzer targets (clang, ASan + UBSan;
# only they and the libraries they link) and runs each for a fixed time, seeded with its
# committed corpus and dictionary. Any crash, sanitizer report, leak, input that takes more
# than 10 s or more than 2 GB fails (libFuzzer exits non-zero and leaves the input in
# $build/fuzz-artifacts/). New inputs found go to a scratch folder, not into fuzz/corpus/.
#
#   scripts/fuzz-smoke.sh              # 60 s per target
#   PABT_FUZZ_SECONDS=600 scripts/fuzz-smoke.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
"$root/scripts/install-deps.sh"
seconds=${PABT_FUZZ_SECONDS:-60}
build=${PABT_FUZZ_BUILD_DIR:-build-fuzz}

cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" -DPABT_FUZZ=ON -DPABT_BUILD_TESTS=OFF \
  -DPABT_BUILD_BENCHMARKS=OFF -DPABT_WERROR=ON
cmake --build "$build" -j"$(nproc)" --target fuzz_scenario fuzz_urdf

mkdir -p "$build/fuzz-artifacts"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for target in scenario urdf; do
  echo "== fuzz_$target: ${seconds} s =="
  mkdir -p "$scratch/$target"
  LSAN_OPTIONS=suppressions="$root/fuzz/lsan.supp" UBSAN_OPTIONS=print_stacktrace=1 \
    "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -dict="fuzz/$target.dict" -artifact_prefix="$build/fuzz-artifacts/$target-" \
    -print_final_stats=1 "$scratch/$target" "fuzz/corpus/$target"
done
echo "fuzz smoke run passed"

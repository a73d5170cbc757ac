#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for SECONDS (default 60)
# from its seed corpus in tests/fuzz/corpus. A crash leaves its input in build-fuzz/ and fails.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
bash scripts/setup.sh
CXX=clang++ cmake -S . -B build-fuzz -DGRANPRESS_FUZZ=ON -DGRANPRESS_SANITIZE=ON -DGRANPRESS_BENCH=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz -j2 --target fuzz_quantity fuzz_card fuzz_csv
for target in quantity card csv; do
  work=build-fuzz/corpus-$target
  mkdir -p "$work"
  cp -n tests/fuzz/corpus/$target/* "$work"/ 2>/dev/null || true
  echo "fuzzing $target for ${seconds}s"
  (cd build-fuzz && ./fuzz_$target -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 "corpus-$target" 2>fuzz-$target.log) || {
    echo "fuzz_$target found a failure: see build-fuzz/fuzz-$target.log and build-fuzz/crash-*"; tail -30 build-fuzz/fuzz-$target.log; exit 1; }
  grep -E "stat::number_of_executed_units" build-fuzz/fuzz-$target.log || true
done

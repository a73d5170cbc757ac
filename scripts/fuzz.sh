#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs the three side by side for
# SECONDS each (default 60) from their seed corpora in tests/fuzz/corpus; .ci/run calls it.
# A crash, a hang (> 10 s on one input) or a leak leaves its input in build-fuzz/ and fails;
# make it a regression (tests/fuzz/regressions/, read by tests/core/fuzz_regression_test.cpp).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
bash scripts/setup.sh fuzz
CXX=clang++ cmake -S . -B build-fuzz -DGRANPRESS_FUZZ=ON -DGRANPRESS_SANITIZE=ON -DGRANPRESS_BENCH=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz -j2 --target fuzz_quantity fuzz_card fuzz_csv
targets=(quantity card csv)
pids=()
for target in "${targets[@]}"; do
  work=build-fuzz/corpus-$target
  mkdir -p "$work"
  cp -n tests/fuzz/corpus/$target/* "$work"/ 2>/dev/null || true
  echo "fuzzing $target for ${seconds}s"
  (cd build-fuzz && exec ./fuzz_$target -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$target-" "corpus-$target" 2>fuzz-$target.log) &
  pids+=($!)
done
failed=0
for k in "${!targets[@]}"; do
  target=${targets[$k]}
  if wait "${pids[$k]}"; then
    grep -E "stat::number_of_executed_units" build-fuzz/fuzz-$target.log | sed "s/^/$target: /" || true
  else
    echo "fuzz_$target found a failure: see build-fuzz/fuzz-$target.log and build-fuzz/$target-*"
    tail -30 build-fuzz/fuzz-$target.log
    failed=1
  fi
done
exit $failed

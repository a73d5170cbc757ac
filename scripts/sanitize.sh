#!/usr/bin/env bash
# The default test suite under AddressSanitizer + UndefinedBehaviorSanitizer, in build-asan/
# (issue 7), also run by .ci/run. Line tables only (-g1): the reports name file and line, and the
# build is cheaper than with full debug information. The cases labelled "long" (whole DEM runs) are
# left out here; they run in the default suite, and shorter cases run the same code under the sanitizers.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build-asan -DGRANPRESS_SANITIZE=ON -DGRANPRESS_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" >/dev/null
cmake --build build-asan -j2
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir build-asan -LE "slow|long" -j2 --output-on-failure

#!/usr/bin/env bash
# The default test suite under AddressSanitizer + UndefinedBehaviorSanitizer, in build-asan/
# (issue 7), also run by .ci/run. Line tables only (-g1): the reports name file and line, and the
# build is cheaper than with full debug information. -O1, as the sanitizers' documentation suggests:
# on a slow 2-core host the library at -O2 took about 750 s to build (from .ci/run's log) and the
# suite 112 s, at -O1 560 s and 159 s, which keeps .ci/run inside its 20 minutes there. The cases
# labelled "long" (whole DEM runs) are left out here; they run in the default suite, and shorter
# cases run the same code under the sanitizers.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build-asan -DGRANPRESS_SANITIZE=ON -DGRANPRESS_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" >/dev/null
cmake --build build-asan -j2
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir build-asan -LE "slow|long" -j2 --output-on-failure

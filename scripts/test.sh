#!/usr/bin/env bash
# The tests: install what is missing, build and run the default test suite (slow DEM cases,
# labelled "slow", are left out; run them with: ctest --test-dir build -L slow).
set -euo pipefail
cd "$(dirname "$0")/.."
# Only what the tests need (the test binary and the CLI it runs); the benches are built by build.sh alone.
bash scripts/build.sh --target granpress_tests
ctest --test-dir build -LE slow -j2 --output-on-failure

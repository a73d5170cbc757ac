#!/usr/bin/env bash
# The main job: install what is missing, build (Release) and run the default case on the MCC card:
# the effective-medium compression curve of the reference die, loaded to 200 MPa and unloaded.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh --target granpress
mkdir -p out
./build/granpress curve --material models/materials/mcc-granules.toml --scenario models/scenarios/die-reference.toml \
  --to-pressure "200 MPa" --unload --out out/curve.csv --json out/curve.json --plot out/curve.png

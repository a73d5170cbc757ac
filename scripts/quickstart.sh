#!/usr/bin/env bash
# The main job: install what is missing, build (Release) and run the default case on the MCC card.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh --target granpress
mkdir -p out
./build/granpress contact --material models/materials/mcc-granules.toml \
  --path "0, 8 um, 3 um, 12 um, 0" --out out/contact.csv --plot out/contact.png

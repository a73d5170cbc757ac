#!/usr/bin/env bash
# The seed paper's study, reproduced (issue 5): DEM and the effective medium on the same bed, the
# original Thornton–Ning law against the capped one, load and unload. Writes docs/validation-NAME.md
# and its figures in docs/validation/NAME/ (NAME: the scenario card's file name).
#   bash scripts/validation.sh [SCENARIO] [--no-transfer]
#     SCENARIO: default models/scenarios/die-reference.toml (~5,000 granules: about an hour of DEM per
#     run on one core). --no-transfer leaves out the calibration transfer (two more DEM runs).
# Each DEM run is skipped when its summary.json exists, so an interrupted validation goes on where it stopped.
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=models/scenarios/die-reference.toml
transfer=1
for arg in "$@"; do
  case $arg in
    --no-transfer) transfer=0 ;;
    *) scenario=$arg ;;
  esac
done
material=models/materials/mcc-granules.toml
bash scripts/build.sh --target granpress
name=$(basename "$scenario" .toml)
work=out/validation/$name
figures=docs/validation/$name
report=docs/validation-$name.md
mkdir -p "$work" "$figures"
# The original law never reaches the target pressure (the bed would pass D = 2 first): it is
# loaded towards D = 1.10 instead, past what a real compact allows, which is the seed paper's point.
# In DEM some granule is crushed past its radius long before that, and the run stops there (exit 3):
# that run is kept in dem-thornton-ning-to-crush/ (curve.csv.partial, stderr.txt), and the law's
# comparison run is loaded to 0.01 below the density it stopped at, rounded down, and unloaded.
original="$work/scenario-original-law.toml"
sed -e 's/^target_pressure = .*/target_density = 1.10/' "$scenario" > "$original"
crush=$work/dem-thornton-ning-to-crush
if [ ! -f "$work/dem-thornton-ning/summary.json" ] && [ ! -f "$crush/stderr.txt" ]; then
  rm -rf "$crush"
  mkdir -p "$crush"
  if ./build/granpress dem --material "$material" --scenario "$original" --model thornton-ning --out-dir "$crush" \
       2> >(tee "$crush/stderr.txt" >&2); then
    mv "$crush" "$work/dem-thornton-ning"  # it reached D = 1.10: that is the comparison run
  elif ! grep -q "the granule is crushed" "$crush/stderr.txt"; then
    echo "validation: the original-law DEM run failed for another reason (see $crush/stderr.txt)" >&2
    exit 1
  fi
fi
if [ -f "$crush/curve.csv.partial" ]; then
  stop=$(python3 -c "import csv,math,sys; rows=list(csv.DictReader(open(sys.argv[1]))); \
print(f'{math.floor((float(rows[-1][\"relative_density\"]) - 0.01) * 100) / 100:.2f}')" "$crush/curve.csv.partial")
  sed -e "s/^target_pressure = .*/target_density = $stop/" "$scenario" > "$original"
fi
# The high-density stage through the medium alone (the card's closure from D0 = 0.64), both laws
# to D = 1.10 and back: where the original law runs on at low pressure and the capped one stiffens.
./build/granpress curve --material "$material" --scenario "$scenario" --model both --to-density 1.10 --unload \
  --out "$work/medium-both-laws.csv" --plot "$figures/medium-both-laws.png" >/dev/null
for law in thornton-ning-capped thornton-ning; do
  card=$scenario
  [ "$law" = thornton-ning ] && card=$original
  if [ ! -f "$work/dem-$law/summary.json" ]; then
    ./build/granpress dem --material "$material" --scenario "$card" --model "$law" --out-dir "$work/dem-$law"
  fi
  ./build/granpress compare --material "$material" --scenario "$card" --dem-run "$work/dem-$law" \
    --out-dir "$work/compare-$law"
  ./build/granpress compare --material "$material" --scenario "$card" --dem-run "$work/dem-$law" \
    --start-density 0.64 --out-dir "$work/compare-$law-from-0.64"
  for f in pressure coordination; do
    cp "$work/compare-$law/$f.png" "$figures/$f-$law.png"
    cp "$work/compare-$law-from-0.64/$f.png" "$figures/$f-$law-from-0.64.png"
  done
done
# Calibration transfer (issue 5): the closures measured on this MCC bed (compare --calibrate, from
# the fill and from D = 0.64), used for a different card (softer: E 6 GPa, Py 80 MPa) and a different
# size distribution (MCC sieved 300-500 um), against each one's own DEM run and its own closures.
# (On die-small, the starch card stops at 18 MPa with a granule crushed past its radius, in a bed 0.9
# of its largest diameters tall, and the MCC card with E 5 GPa and Py 60 MPa the same way (64 N on a
# granule of 107.5 um radius, bed 1.26 diameters tall). Hence the softer card here: E 6 GPa, Py 80 MPa.)
calibration=$work/calibration
if [ "$transfer" = 1 ]; then
  ./build/granpress compare --material "$material" --scenario "$scenario" --dem-run "$work/dem-thornton-ning-capped" \
    --calibrate --out-dir "$calibration" >/dev/null
  ./build/granpress compare --material "$material" --scenario "$scenario" --dem-run "$work/dem-thornton-ning-capped" \
    --calibrate --start-density 0.64 --out-dir "$calibration-from-0.64" >/dev/null
  narrow=$work/mcc-granules-300-500um.toml
  sed -e 's/^min_diameter = .*/min_diameter = "300 um"/' -e 's/^max_diameter = .*/max_diameter = "500 um"/' \
    -e 's/^size = .*/size = "assumed: the MCC card sieved to 300-500 um, for the calibration-transfer test"/' \
    "$material" > "$narrow"
  soft=$work/mcc-granules-softer.toml
  sed -e 's/^name = .*/name = "MCC-like granules, softer (E 6 GPa, Py 80 MPa)"/' \
    -e 's/^young_modulus = "7.5 GPa"/young_modulus = "6 GPa"/' -e 's/^yield_pressure = "100 MPa"/yield_pressure = "80 MPa"/' \
    -e 's/^young_modulus = "assumed.*/young_modulus = "assumed: the MCC card made softer, for the calibration-transfer test"/' \
    -e 's/^yield_pressure = "assumed.*/yield_pressure = "assumed: the MCC card made softer, for the calibration-transfer test"/' \
    "$material" > "$soft"
  for case in soft narrow; do
    card=$soft
    [ "$case" = narrow ] && card=$narrow
    if [ ! -f "$work/dem-$case/summary.json" ]; then
      ./build/granpress dem --material "$card" --scenario "$scenario" --out-dir "$work/dem-$case"
    fi
    run_compare() { ./build/granpress compare --material "$card" --scenario "$scenario" --dem-run "$work/dem-$case" "$@"; }
    run_compare --out-dir "$work/transfer-$case-own"
    run_compare --start-density 0.64 --out-dir "$work/transfer-$case-own-from-0.64"
    run_compare --closure-file "$calibration/closure.toml" --out-dir "$work/transfer-$case-closure"
    run_compare --closure-file "$calibration/closure-linear.toml" --out-dir "$work/transfer-$case-closure-linear"
    run_compare --start-density 0.64 --closure-file "$calibration-from-0.64/closure-linear.toml" \
      --out-dir "$work/transfer-$case-closure-linear-from-0.64"
  done
fi
python3 scripts/validation_report.py "$work" "$scenario" "validation/$name" > "$report.tmp"
mv "$report.tmp" "$report"
echo "wrote $report"

#!/usr/bin/env bash
# The seed paper's study, reproduced (issue 5): DEM and the effective medium on the same bed, the
# original Thornton–Ning law against the capped one, load and unload. Writes docs/validation-NAME.md
# (docs/validation.md for the reference bed) and its figures in docs/validation/NAME/ (NAME: the
# scenario card's file name).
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
[ "$name" = die-reference ] && report=docs/validation.md  # the seed paper's bed: the report issue 5 asks for
mkdir -p "$work" "$figures"
# A DEM run into DIR, skipped when DIR/summary.json exists. Where a granule is crushed past its
# radius (exit 3, "the granule is crushed"), the run is kept in DIR-to-crush/ (curve.csv.partial,
# stderr.txt) and made again to 0.01 below the density it stopped at, rounded down, and unloaded.
# The scenario the run in DIR used is left in DIR.scenario.toml, for its comparison.
#   dem_run DIR MATERIAL SCENARIO [granpress dem flags]
dem_run() {
  local dir=$1 card=$2 protocol=$3
  shift 3
  local crush=$dir-to-crush used=$dir.scenario.toml
  if [ ! -f "$dir/summary.json" ] && [ ! -f "$crush/stderr.txt" ]; then
    rm -rf "$crush"
    mkdir -p "$crush"
    if ./build/granpress dem --material "$card" --scenario "$protocol" "$@" --out-dir "$crush" \
         2> >(tee "$crush/stderr.txt" >&2); then
      rm -rf "$dir"
      mv "$crush" "$dir"
    elif ! grep -q "the granule is crushed" "$crush/stderr.txt"; then
      echo "validation: the DEM run for $dir failed (see $crush/stderr.txt)" >&2
      exit 1
    fi
  fi
  if [ -f "$crush/curve.csv.partial" ]; then
    local stop
    stop=$(python3 -c "import csv,math,sys; rows=list(csv.DictReader(open(sys.argv[1]))); \
print(f'{math.floor((float(rows[-1][\"relative_density\"]) - 0.01) * 100) / 100:.2f}')" "$crush/curve.csv.partial")
    sed -e "s/^target_pressure = .*/target_density = $stop/" -e "s/^target_density = .*/target_density = $stop/" \
      "$protocol" > "$used"
    [ -f "$dir/summary.json" ] || ./build/granpress dem --material "$card" --scenario "$used" "$@" --out-dir "$dir"
  else
    cp "$protocol" "$used"
  fi
}
# The original law never reaches the target pressure (the bed would pass D = 2 first): it is
# loaded towards D = 1.10 instead, past what a real compact allows, which is the seed paper's point.
# In DEM a granule is crushed past its radius long before that (dem_run then loads to just below).
original="$work/scenario-original-law.toml"
sed -e 's/^target_pressure = .*/target_density = 1.10/' "$scenario" > "$original"
# The high-density stage through the medium alone (the card's closure from D0 = 0.64), both laws
# to D = 1.10 and back: where the original law runs on at low pressure and the capped one stiffens.
./build/granpress curve --material "$material" --scenario "$scenario" --model both --to-density 1.10 --unload \
  --out "$work/medium-both-laws.csv" --plot "$figures/medium-both-laws.png" >/dev/null
for law in thornton-ning-capped thornton-ning; do
  protocol=$scenario
  [ "$law" = thornton-ning ] && protocol=$original
  dem_run "$work/dem-$law" "$material" "$protocol" --model "$law"
  used=$work/dem-$law.scenario.toml
  ./build/granpress compare --material "$material" --scenario "$used" --dem-run "$work/dem-$law" \
    --out-dir "$work/compare-$law"
  ./build/granpress compare --material "$material" --scenario "$used" --dem-run "$work/dem-$law" \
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
  capped=$work/dem-thornton-ning-capped
  ./build/granpress compare --material "$material" --scenario "$capped.scenario.toml" --dem-run "$capped" \
    --calibrate --out-dir "$calibration" >/dev/null
  ./build/granpress compare --material "$material" --scenario "$capped.scenario.toml" --dem-run "$capped" \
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
    dem_run "$work/dem-$case" "$card" "$scenario"
    run_compare() {
      ./build/granpress compare --material "$card" --scenario "$work/dem-$case.scenario.toml" --dem-run "$work/dem-$case" "$@"
    }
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

#!/usr/bin/env bash
# Installs every Debian package granpress needs to build, test, benchmark and plot.
# Idempotent and quiet when everything is present. Run as root on Debian 12.
#   bash scripts/setup.sh        the build, tests, benchmarks and plots
#   bash scripts/setup.sh fuzz   also clang and its libFuzzer runtime (scripts/fuzz.sh)
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libsundials-dev libeigen3-dev libboost-dev libgsl-dev catch2 libtomlplusplus-dev
  libcli11-dev libfmt-dev nlohmann-json3-dev libbenchmark-dev gnuplot-nox python3
)
[ "${1:-}" = fuzz ] && packages+=(clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "granpress setup: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "granpress setup: these packages are missing and installing them needs root: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null

#!/usr/bin/env bash
# Installs the Debian packages ctrlbench builds with, if any is missing.
# As root it runs apt-get; otherwise it prints the exact install line and stops.
# Idempotent: with everything present it only says so.
set -euo pipefail

packages=(
  build-essential cmake
  libeigen3-dev nlohmann-json3-dev libboost-dev
  libbenchmark-dev googletest libgtest-dev libgmock-dev
  libcli11-dev libssl-dev
  gnuplot-nox
)
if [ "${CTRLBENCH_WITH_TOOLS:-0}" = 1 ]; then
  packages+=(libbenchmark-tools)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} build packages are installed"
  exit 0
fi

line="apt-get install -y --no-install-recommends ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages: ${missing[*]}" >&2
  echo "setup: run as root:  apt-get update && $line" >&2
  exit 1
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
$line

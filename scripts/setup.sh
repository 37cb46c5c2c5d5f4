#!/usr/bin/env bash
# Idempotent, non-interactive setup for a fresh Debian 12 machine (run as root).
# Installs the compiler, CMake and every library the build and the tests need,
# only when something is missing, so a second run costs a few seconds.
set -euo pipefail
pkgs=(build-essential cmake pkg-config git
      libbox2d-dev libeigen3-dev nlohmann-json3-dev libcli11-dev libboost-dev
      libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox chromium python3-vtk9
      clang libclang-rt-14-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

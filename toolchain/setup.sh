#!/usr/bin/env bash
# Idempotent set-up: apt-get installs exactly the Debian packages the build needs,
# skipping those already present. Safe to run repeatedly.
set -euo pipefail

PACKAGES=(
  cmake
  g++
  clang
  libeigen3-dev
  libccd-dev
  libgtest-dev
  libbenchmark-dev
  nlohmann-json3-dev
  libfcl-dev
  python3-matplotlib
  parallel
  tshark
  gcc-arm-none-eabi
  libstdc++-arm-none-eabi-newlib
  qemu-system-arm
)

missing=()
for p in "${PACKAGES[@]}"; do
  if dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    echo "setup: $p already installed"
  else
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "setup: nothing to install"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

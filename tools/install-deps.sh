#!/usr/bin/env bash
# Install the Debian packages gtsom-nav builds on. Idempotent; quiet when all is present.
# Uses sudo when not root. Debian 12 (bookworm) is the reference platform.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  python3 python3-dev python3-venv python3-pip
  libeigen3-dev        # GTSOM math (Eigen 3.4)
  libbox2d-dev         # robot physics and ray sensors (Box2D 2.4)
  libmrpt-maps-dev     # occupancy grids (MRPT 2.5)
  libmrpt-slam-dev     # ICP-SLAM, particle-filter localization (MRPT 2.5)
  libgtest-dev         # C++ tests
  zlib1g-dev           # gzip rawlogs (io/rawlog.cpp)
  mrpt-common          # real robot logs and maps (share/mrpt/datasets) and MRPT's icp-slam configs: the real-data tests
)

missing=()
for p in "${packages[@]}"; do
  # A package counts as present when dpkg says it is installed ("ii").
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# Interpreters not from Debian (pyenv, conda) bring their own venv and headers.
if [ "$(command -v python3 || true)" != "/usr/bin/python3" ]; then
  kept=()
  for p in "${missing[@]}"; do
    case "$p" in python3|python3-dev|python3-venv|python3-pip) ;; *) kept+=("$p") ;; esac
  done
  missing=("${kept[@]+"${kept[@]}"}")
fi
# cmake from pip/pyenv is fine as long as it is recent enough.
if command -v cmake >/dev/null 2>&1; then
  kept=()
  for p in "${missing[@]+"${missing[@]}"}"; do [ "$p" = cmake ] || kept+=("$p"); done
  missing=("${kept[@]+"${kept[@]}"}")
fi

[ ${#missing[@]} -eq 0 ] && exit 0

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null

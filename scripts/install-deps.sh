#!/usr/bin/env bash
# Installs the Debian 12 packages flapsim builds, tests and plots with, when they are missing.
# Idempotent: packages already installed are left alone and nothing is downloaded for them.
# Uses sudo when not run as root. Set FLAPSIM_SKIP_DEPS=1 to skip (e.g. on a non-Debian system).
# `install-deps.sh fuzz` also installs what `make fuzz` needs (clang-14, libFuzzer, its OpenMP).
set -euo pipefail

if [[ "${FLAPSIM_SKIP_DEPS:-0}" == "1" ]]; then
  echo "install-deps: FLAPSIM_SKIP_DEPS=1, not checking packages"
  exit 0
fi

packages=(
  # build
  cmake g++ make pkg-config clang-format
  # libraries (see ../DESIGN and docs/DEPENDENCIES in README)
  libeigen3-dev libfftw3-dev libfftw3-mpi-dev libopenmpi-dev openmpi-bin
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev zlib1g-dev
  # MuJoCo 2.2.2: cross-check of the exported MJCF skeleton (tests/bird/mujoco_test.cpp)
  libmujoco-dev
  # plots (tools/plot.py runs on /usr/bin/python3)
  python3-matplotlib python3-numpy
  # rendered 3-D wake pictures (tools/render_wake.py: VTK offscreen under xvfb-run)
  python3-vtk9
  # airfoil polars (tools/make_polar.sh): xfoil on a private X display
  xfoil xvfb xauth xfonts-base
)

if [[ "${1:-}" == "fuzz" ]]; then
  packages+=(clang-14 libfuzzer-14-dev libomp-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} Debian packages present"
  exit 0
fi

if ! command -v apt-get >/dev/null 2>&1; then
  echo "install-deps: error: missing packages (${missing[*]}) and no apt-get on this system" >&2
  exit 1
fi

sudo=""
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
    echo "install-deps: error: not root and no sudo; install: ${missing[*]}" >&2
    exit 1
  fi
fi

echo "install-deps: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"

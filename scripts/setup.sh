#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine for vesicle and builds it. Safe to run again.
#   scripts/setup.sh            # release build in build/release
#   scripts/setup.sh debug      # ASan+UBSan debug build in build/debug
#   scripts/setup.sh fuzz       # clang libFuzzer targets in build/fuzz (docs/fuzzing.md)
set -euo pipefail
preset="${1:-release}"
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libsuitesparse-dev libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenblas0-serial libmumps-seq-dev libmetis-dev zlib1g-dev
  python3 python3-dev python3-numpy python3-matplotlib python3-vtk9 pybind11-dev python3-pytest
  slurm-wlm munge
)
# libFuzzer ships in libclang-rt-14-dev; clang needs libomp for find_package(OpenMP).
if [[ $preset == fuzz ]]; then packages+=(clang libclang-rt-14-dev libomp-14-dev); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi

cmake --preset "$preset"
cmake --build --preset "$preset"

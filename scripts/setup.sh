#!/usr/bin/env bash
# Installs every build and run dependency from Debian's archive. Idempotent: skips apt when all
# packages are already present. Run as root (CI and the dev machines are root) or with sudo.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ninja-build
  libmujoco-dev libqhull-dev
  libmujoco-samples  # mujoco-testspeed, mujoco-testxml: the physics limit and model checks (benchmarks)
  libeigen3-dev libyaml-cpp-dev libhdf5-dev hdf5-tools
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev
  libglfw3-dev liblodepng-dev xvfb xauth libgl1-mesa-dri libglx-mesa0
  python3-numpy python3-h5py python3-matplotlib
  ffmpeg  # skillagent run --video
  strace  # cli.install_eval_and_run_reports: the installed binary opens nothing in the source tree
  nlohmann-json3-dev zlib1g-dev
  openmpi-bin libopenmpi-dev  # mpirun -np N skillagent train (optional at build time)
  clang libomp-dev  # the sanitized build (ASan + UBSan + libFuzzer's coverage, OpenMP): scripts/configure_sanitized.sh
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present" >&2
  exit 0
fi

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "setup: installing ${missing[*]}" >&2
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done" >&2

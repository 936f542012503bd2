#!/usr/bin/env bash
# Installs the Debian packages ltsim builds and runs with. Does nothing when they are all present,
# so `make test` and `make demo` stay fast and offline on a machine that is already set up.
set -euo pipefail
packages=(
  cmake make g++ pkg-config
  # libqhull-dev: the headers that Debian's mujoco CMake target lists as an include path
  libmujoco-dev libqhull-dev libeigen3-dev libyaml-cpp-dev libcli11-dev
  libosmesa6-dev zlib1g-dev ffmpeg
  # chromium: the report's test opens it in a real browser (headless)
  chromium
  libgtest-dev googletest libbenchmark-dev
  # the fuzz targets: clang 14 and its libFuzzer, ASan and UBSan runtimes (libclang_rt.*)
  clang libclang-rt-14-dev
  # the one-node Slurm that tests/cluster/slurm_test.sh starts (cluster.slurm)
  slurmctld slurmd slurm-client munge
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs every Debian 12 package anyact needs. Idempotent; quiet unless something fails.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config ccache clang-format git iproute2
  # DDS: both vendors, their code generators and tools
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools cyclonedds-dev cyclonedds-tools
  # simulation and rendering on the CPU
  libmujoco-dev libqhull-dev libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libbox2d-dev
  # maths, vision, learning
  libeigen3-dev libopencv-dev libtorch-dev libopenblas0-pthread
  # data, config, logging, command line, tests, benchmarks
  libhdf5-dev libyaml-cpp-dev libspdlog-dev libfmt-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
)

sudo_cmd=()
if [ "$(id -u)" != 0 ]; then sudo_cmd=(sudo); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

log=$(mktemp)
trap 'rm -f "$log"' EXIT
export DEBIAN_FRONTEND=noninteractive
install() { "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" >"$log" 2>&1; }
# A machine that never ran apt-get update cannot find the packages: update once and retry.
if ! install; then
  if ! "${sudo_cmd[@]}" apt-get update -q >"$log" 2>&1 || ! install; then
    echo "setup.sh: installing ${missing[*]} failed:" >&2
    tail -n 30 "$log" >&2
    exit 1
  fi
fi
echo "setup.sh: installed ${#missing[@]} packages"

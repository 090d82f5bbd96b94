#!/usr/bin/env bash
# Installs the Debian 12 packages coopsim needs (only those missing), then
# configures and builds the release preset.
# Idempotent: a second run installs nothing and rebuilds only what changed.
#   usage: bash scripts/install.sh [preset]      (preset: release | debug | asan)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"

packages=(
  build-essential cmake ninja-build pkg-config python3
  sumo sumo-tools
  libeigen3-dev libpcl-dev libembree-dev libtbb-dev
  cyclonedds-dev cyclonedds-tools
  libtorch-dev libopenblas0-pthread
  libcli11-dev libspdlog-dev nlohmann-json3-dev libyaml-cpp-dev libpugixml-dev zlib1g-dev
  libsqlite3-dev libcpp-httplib-dev
  libgtest-dev libgmock-dev libbenchmark-dev chromium
  iproute2  # `ip netns` for the two-host (network namespace) test
  nftables  # packet loss on that test's link (tests/jobs/run_netns_faults_test.cpp)
  python3-open3d  # the OpenCOOD interop test (tests/dataset/pcd_open3d_test.cpp)
  slurm-wlm munge  # the single-node Slurm array test of `coopsim bench --shard` (tests/slurm)
  clang libclang-rt-14-dev  # the libFuzzer targets (tests/fuzz; the runtime is only Recommended)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "coopsim: installing ${#missing[@]} missing packages: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "coopsim: installing packages needs root (run as root or with sudo)" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
if [ ! -f "build/$preset/build.ninja" ]; then
  cmake --preset "$preset" >/dev/null
fi
# Two jobs: a TU including torch takes ~1.2 GB and the machine has 2 cores.
cmake --build --preset "$preset" -j "${COOPSIM_JOBS:-2}"

# The fuzz tree (tests/fuzz, clang's libFuzzer) is built by ctest's fuzz.build test
# (tests/fuzz/build_fuzz_tree.sh), so only the test command pays for it.

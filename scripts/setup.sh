#!/usr/bin/env bash
# Installs the Debian packages taskframe needs (only those missing) and builds it.
# Environment: BUILD_DIR (default build), BUILD_TYPE (default Release), TASKFRAME_WERROR (ON/OFF),
# TASKFRAME_SANITIZE (ON/OFF: AddressSanitizer + UndefinedBehaviorSanitizer), TASKFRAME_BENCH
# (ON/OFF: the benchmarks in bench/).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make pkg-config libeigen3-dev libbullet-dev libbullet-extras-dev libyaml-cpp-dev
  catch2 libcli11-dev libbenchmark-dev liborocos-kdl-dev libboost-math-dev python3 python3-jsonschema
  chromium)  # chromium: the run report's browser test
# The run report page is bundled with Node.js and npm; Debian's only when there is no node.
command -v node >/dev/null || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build_dir=${BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" \
  -DTASKFRAME_WERROR="${TASKFRAME_WERROR:-OFF}" -DTASKFRAME_SANITIZE="${TASKFRAME_SANITIZE:-OFF}" \
  -DTASKFRAME_BENCH="${TASKFRAME_BENCH:-ON}" >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)"

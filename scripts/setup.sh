#!/usr/bin/env bash
# Installs the Debian packages taskframe needs (only those missing) and builds it
# (`--packages-only`: installs, does not build).
# Environment: BUILD_DIR (default build), BUILD_TYPE (default Release), TASKFRAME_WERROR (ON/OFF),
# TASKFRAME_SANITIZE (ON/OFF: AddressSanitizer + UndefinedBehaviorSanitizer), TASKFRAME_BENCH
# (ON/OFF: the benchmarks in bench/), TASKFRAME_SHARED (ON/OFF: shared libraries, default ON),
# TASKFRAME_FUZZ (ON/OFF: also the fuzz targets, with clang-14 and libFuzzer; the sanitizers on).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make pkg-config libeigen3-dev libbullet-dev libbullet-extras-dev libyaml-cpp-dev
  catch2 libcli11-dev libbenchmark-dev liborocos-kdl-dev libboost-math-dev python3 python3-jsonschema
  python3-yaml  # the envelope spot check and the campaign tests read YAML
  libginac-dev  # GiNaC (with CLN): the closed forms of `taskframe dynamics --symbolic`
  liburdfdom-dev  # URDF robots (urdfdom, with TinyXML and console_bridge)
  libkdl-parser-dev libdart-dev libdart-utils-urdf-dev  # the URDF tests' oracles: KDL's and DART's readers
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib  # the Python package
  chromium  # chromium: the run report's browser test
  slurm-wlm munge)  # the campaign tests' one-node Slurm cluster (tests/campaign/slurm_cluster.sh)
# The run report page is bundled with Node.js and npm; Debian's only when there is no node.
command -v node >/dev/null || packages+=(nodejs npm)
fuzz=${TASKFRAME_FUZZ:-OFF}
[[ $fuzz == ON ]] && packages+=(clang-14 libfuzzer-14-dev libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  # Packages start their services on installation (invoke-rc.d), munge's and Slurm's too: the
  # tests start their own daemons, and without systemd or a config in /etc/slurm the packages'
  # would only linger or fail, failing the installation. While apt-get runs, a policy-rc.d (the
  # Debian way to say "start no service") forbids them, unless one is in place (containers).
  policy=/usr/sbin/policy-rc.d own_policy=0
  if [[ ! -e $policy ]]; then
    own_policy=1
    trap '"${sudo_cmd[@]}" rm -f "$policy"' EXIT  # also when apt-get fails
    printf '#!/bin/sh\nexit 101\n' | "${sudo_cmd[@]}" tee "$policy" >/dev/null
    "${sudo_cmd[@]}" chmod 0755 "$policy"
  fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
  if ((own_policy)); then "${sudo_cmd[@]}" rm -f "$policy"; trap - EXIT; fi
fi

[[ ${1:-} == --packages-only ]] && exit 0
build_dir=${BUILD_DIR:-build}
[[ $fuzz == ON ]] && export CXX=${CXX:-clang++-14}  # libFuzzer is clang's
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" \
  -DTASKFRAME_WERROR="${TASKFRAME_WERROR:-OFF}" -DTASKFRAME_SANITIZE="${TASKFRAME_SANITIZE:-OFF}" \
  -DTASKFRAME_BENCH="${TASKFRAME_BENCH:-ON}" -DBUILD_SHARED_LIBS="${TASKFRAME_SHARED:-ON}" \
  -DTASKFRAME_FUZZ="$fuzz" >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)"

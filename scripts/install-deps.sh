#!/usr/bin/env bash
# Installs mmocap's build and test dependencies from Debian's packages.
# Idempotent: packages that are already installed are skipped, and apt is not touched when nothing is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libcli11-dev nlohmann-json3-dev libfast-float-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev libhdf5-dev
  python3-dev python3-pybind11 pybind11-dev python3-numpy python3-pytest  # the Python module and its tests
  python3-matplotlib python3-distributed  # examples/python's plot; mmocap.batch on a Dask cluster (and its test)
  chromium libpng-dev librsvg2-bin  # the report's browser test (and its PNG decoding); PNG figures (optional)
  time         # /usr/bin/time: peak memory in scripts/speed.sh
  libjs-three  # three.js, inlined into the report for its 3D playback
  clang libfuzzer-14-dev            # the readers' fuzzers (scripts/fuzz.sh, docs/RELIABILITY.md)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs a build (cmake --install) into BUILD_DIR/install and builds and runs examples/consumer against it with
# find_package(mmocap), as another project would: scripts/consumer.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="$(cd "${1:-$root/build}" && pwd)"
prefix="$build_dir/install"
rm -rf "$prefix" "$build_dir/consumer"
cmake --install "$build_dir" --prefix "$prefix" >/dev/null
generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
cmake -S "$root/examples/consumer" -B "$build_dir/consumer" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER} >/dev/null
cmake --build "$build_dir/consumer" --parallel "$(nproc)" >/dev/null
"$build_dir/consumer/mmocap_consumer"

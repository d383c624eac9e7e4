#!/usr/bin/env bash
# Installs the dependencies (tools/setup.sh) and builds hxtube in build/ (Release): every target,
# or the ones named (tools/build.sh hxtube).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build build -j "$(nproc)" ${targets[@]+"${targets[@]}"}

#!/usr/bin/env bash
# The whole test suite from a fresh Debian 12 machine: dependencies, build, ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
# Open MPI refuses root without these; CI runs as root on 2 cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --test-dir build --output-on-failure -j "$(nproc)"

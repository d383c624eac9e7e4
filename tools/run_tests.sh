#!/usr/bin/env bash
# The whole test suite from a fresh Debian 12 machine: dependencies, build, ctest, every shell
# block of README.md and docs/ as written (on cut-down configs); then the suite again under
# AddressSanitizer and UndefinedBehaviorSanitizer, and a short libFuzzer run on the config parser.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
# Open MPI refuses root without these; CI runs as root on 2 cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
jobs=$(nproc --all)
ctest --test-dir build --output-on-failure -j "$jobs"
/usr/bin/python3 tools/run_doc_commands.py

# Sanitizers. Open MPI's own allocations are not ours to report: leak detection off.
# The stress test runs 1000 sets there (10000 above), and the regression test one pass of its
# three: the sanitizers look for memory and UB errors, which these exercise as well as the rest.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DHXTUBE_SANITIZE=ON > /dev/null
cmake --build build-asan -j "$jobs"
HXTUBE_STRESS_N=1000 HXTUBE_SANITIZED=1 ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs"

# Fuzz the config parser for 30 s from the shipped configs and the regression corpus.
# -O1 without debug information: the build, not the 30 s of fuzzing, is what this step costs.
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE=-O1 -DHXTUBE_FUZZ=ON \
  -DHXTUBE_PYTHON=OFF > /dev/null
cmake --build build-fuzz --target config_fuzzer -j "$jobs"
corpus=$(mktemp -d)
cp configs/*.json tests/fuzz/corpus/* "$corpus"/
(cd "$corpus" && "$OLDPWD/build-fuzz/config_fuzzer" -max_total_time=30 -max_len=4096 "$corpus" 2>&1 | tail -2)
rm -rf "$corpus"

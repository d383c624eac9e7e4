#!/usr/bin/env bash
# The main job from a fresh Debian 12 machine: dependencies, build, then the built-in default
# sweep (the paper's Fig. 7: damping ratio and peak response against force amplitude) on all
# cores, leaving the table and the plot in results/.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh hxtube  # the command line only: the tests are tools/run_tests.sh's
mkdir -p results
build/hxtube sweep --out results/fig7.h5 --force
build/hxtube query results/fig7.h5 --select amplitude_N,resonant_frequency_Hz,peak_amplitude_m,zeta,zeta_status
/usr/bin/python3 tools/plot_fig7.py results/fig7.h5 -o results/fig7.png

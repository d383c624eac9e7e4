#!/usr/bin/env bash
# Installs hxtube's build and run dependencies from Debian packages (idempotent).
set -euo pipefail
pkgs=(build-essential cmake pkg-config libeigen3-dev libhdf5-dev nlohmann-json3-dev libfmt-dev
      doctest-dev libcli11-dev libmuparser-dev libopenmpi-dev openmpi-bin
      python3-h5py python3-matplotlib python3-numpy python3-pandas python3-xarray python3-pytest
      python3-jsonschema python3-setuptools python3-pip pybind11-dev python3-dev libspectra-dev clang libclang-rt-14-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

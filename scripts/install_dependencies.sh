#!/usr/bin/env bash
# Installs the build and test dependencies from Debian 12's packages (run as root or with sudo).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  g++ cmake make libcgal-dev libeigen3-dev libboost-dev libgmp-dev libmpfr-dev \
  libgtest-dev libtet1.5-dev libtbb-dev librsvg2-bin doxygen libjs-mathjax gmsh \
  pybind11-dev python3-dev python3-pybind11 python3-numpy python3-pytest python3-meshio \
  python3-matplotlib python3-h5py python3-setuptools python3-pip clang libclang-rt-14-dev >/dev/null
echo "dependencies installed"

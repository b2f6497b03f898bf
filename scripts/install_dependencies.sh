#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Installs the Debian packages Shape_interpolation needs, when missing.
set -euo pipefail
packages="g++ cmake make libcgal-dev libeigen3-dev libboost-dev libboost-test-dev libboost-graph-dev libsuitesparse-dev libopenblas0-serial libtbb-dev libopenmesh-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libosmesa6-dev libgl-dev doxygen graphviz xz-utils pybind11-dev python3-dev python3-numpy python3-pytest python3-venv python3-build blender"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "Installing:$missing"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y --no-install-recommends $missing
fi

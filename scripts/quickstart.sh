#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Sets everything up (dependencies, configure, build) and runs the demo:
# a tube wound into a 3-turn helix, frames at t = 0, 0.25, 0.5, 0.75, 1 in demo_output/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
build/shape_interpolate --demo demo_output

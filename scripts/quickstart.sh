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
# A picture of the demo frames, when render_filmstrip was built (it needs OSMesa and stb).
if [ -x build/render_filmstrip ]; then
  build/render_filmstrip --up z --view 20,50 --width 200 --height 480 \
    --labels "t=0,t=0.25,t=0.5,t=0.75,t=1" -o demo_output/filmstrip.png \
    demo_output/frame_000{0,1,2,3,4}.obj && echo "Picture of the frames: demo_output/filmstrip.png" ||
    echo "render_filmstrip failed; no picture of the frames" >&2
fi

#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Sets everything up (dependencies, configure, build) and runs the demo:
# a tube wound into a 3-turn helix, frames at t = 0, 0.25, 0.5, 0.75, 1 in demo_output/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
# The Python module is built for Debian's interpreter, for which install_dependencies.sh
# installed numpy and pytest (a python3 earlier in PATH, such as pyenv's, may lack them).
python=()
[ -x /usr/bin/python3 ] && python=(-DPython3_EXECUTABLE=/usr/bin/python3)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${python[@]}"
cmake --build build -j"$(nproc)"
build/shape_interpolate --demo demo_output
# A picture of the demo frames, when render_filmstrip was built (it needs OSMesa and stb).
if [ -x build/render_filmstrip ]; then
  build/render_filmstrip --up z --view 20,50 --width 200 --height 480 \
    --labels "t=0,t=0.25,t=0.5,t=0.75,t=1" -o demo_output/filmstrip.png \
    demo_output/frame_000{0,1,2,3,4}.obj && echo "Picture of the frames: demo_output/filmstrip.png" ||
    echo "render_filmstrip failed; no picture of the frames" >&2
fi

#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Regenerates the filmstrips in doc/figures/ with shape_interpolate and render_filmstrip:
#   linear_blend_lion.png                lion-poses 01, the linear blend and the library's
#                                        frame at t = 0.5 (scripts/linear_blend_frames.py, with
#                                        the Python module of BUILD_DIR), 05
#   filmstrip_helix.png                  the demo, tube -> 3-turn helix, t = 0 .. 1
#   filmstrip_lion.png                   lion-poses 01 -> 05, t = 0, 0.25, 0.5, 0.75, 1
#   filmstrip_lion_coherence.png         lion-poses 01 -> 05, t = 0.475 .. 0.6 in steps of
#                                        0.025: independent frames (top), the coherent path
#                                        (bottom), both of --frames 41
#   filmstrip_elephant_extrapolation.png elephant-gallop 05 -> 15, t = -0.25, 0, 0.5, 1, 1.25
#   shape_space_lion.png                 lion-poses 01..05 on a pentagon, the 3 x 3 grid
#                                        points inside it (examples/shape_space)
#   constrained_scaling_lion.png         lion-poses 01 -> 05 with the head scaled by 1 + t
#                                        (examples/constrained_scaling)
# usage: scripts/make_figures.sh BUILD_DIR DATA_DIR [OUT_DIR]
#   BUILD_DIR holds shape_interpolate and render_filmstrip; DATA_DIR holds lion-poses/ and
#   elephant-gallop/ (see the benchmarks); OUT_DIR defaults to doc/figures.
set -euo pipefail
if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: $0 BUILD_DIR DATA_DIR [OUT_DIR]" >&2
  exit 2
fi
build=$1
data=$2
out=${3:-"$(dirname "$0")/../doc/figures"}
for program in shape_interpolate render_filmstrip examples/shape_space examples/constrained_scaling; do
  if [ ! -x "$build/$program" ]; then
    echo "$0: $build/$program not found" >&2
    exit 1
  fi
done
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "lion-poses 01 -> 05 at t = 0.5: the linear blend and the library"
python=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' "$build/CMakeCache.txt")
energies=$(PYTHONPATH="$build/python" "${python:-python3}" "$(dirname "$0")/linear_blend_frames.py" \
  "$data/lion-poses/01.obj" "$data/lion-poses/05.obj" 0.5 "$work/blend")
linear=$(awk '$1 == "linear" { print $2 }' <<<"$energies")
library=$(awk '$1 == "library" { print $2 }' <<<"$energies")
"$build/render_filmstrip" --view 60,15 --width 320 --height 320 \
  --labels "pose 01,linear blend: E=$linear,this library: E=$library,pose 05" -o "$out/linear_blend_lion.png" \
  "$data/lion-poses/01.obj" "$work/blend/linear.obj" "$work/blend/library.obj" "$data/lion-poses/05.obj"

echo "helix (demo)"
"$build/shape_interpolate" --demo "$work/demo" >/dev/null
"$build/render_filmstrip" --up z --view 20,50 --width 200 --height 480 \
  --labels "t=0,t=0.25,t=0.5,t=0.75,t=1" -o "$out/filmstrip_helix.png" "$work"/demo/frame_000{0,1,2,3,4}.obj

echo "lion-poses 01 -> 05"
"$build/shape_interpolate" --frames 5 -o "$work/lion_%d.obj" "$data/lion-poses/01.obj" "$data/lion-poses/05.obj"
"$build/render_filmstrip" --view 60,15 --width 320 --height 320 \
  --labels "t=0,t=0.25,t=0.5,t=0.75,t=1" -o "$out/filmstrip_lion.png" "$work"/lion_{0,1,2,3,4}.obj

echo "lion-poses 01 -> 05 around t = 0.525: independent frames and the coherent path"
"$build/shape_interpolate" --frames 41 --independent-frames -o "$work/lion_independent_%d.obj" \
  "$data/lion-poses/01.obj" "$data/lion-poses/05.obj"
"$build/shape_interpolate" --frames 41 -o "$work/lion_path_%d.obj" "$data/lion-poses/01.obj" "$data/lion-poses/05.obj"
labels="t=0.475,t=0.5,t=0.525,t=0.55,t=0.575,t=0.6"
"$build/render_filmstrip" --columns 6 --view 60,15 --width 200 --height 200 --labels "$labels,$labels" \
  -o "$out/filmstrip_lion_coherence.png" "$work"/lion_independent_{19,20,21,22,23,24}.obj \
  "$work"/lion_path_{19,20,21,22,23,24}.obj

echo "elephant-gallop 05 -> 15, extrapolated"
times=(-0.25 0 0.5 1 1.25)
frames=()
for t in "${times[@]}"; do
  "$build/shape_interpolate" --t "$t" -o "$work/elephant_$t.obj" \
    "$data/elephant-gallop/05.obj" "$data/elephant-gallop/15.obj"
  frames+=("$work/elephant_$t.obj")
done
"$build/render_filmstrip" --view 70,12 --width 320 --height 250 \
  --labels "$(printf 't=%s,' "${times[@]}" | sed 's/,$//')" \
  -o "$out/filmstrip_elephant_extrapolation.png" "${frames[@]}"
echo "lion-poses shape space"
"$build/examples/shape_space" --grid 5 -o "$work/space" "$data"/lion-poses/0{1,2,3,4,5}.obj
grid=()
for j in 3 2 1; do
  for i in 1 2 3; do
    grid+=("$work/space/frame_${i}_${j}.obj")
  done
done
"$build/render_filmstrip" --columns 3 --view 60,15 --width 260 --height 260 -o "$out/shape_space_lion.png" "${grid[@]}"
echo "lion-poses shape space: the live cursor around the pentagon"
"$build/render_filmstrip" --columns 7 --view 60,15 --width 200 --height 200 \
  --labels "0 deg (jump),60 deg,120 deg,180 deg,240 deg,300 deg,360 deg (settled)" \
  -o "$out/cursor_lion.png" "$work"/space/cursor_{0,1,2,3,4,5}.obj "$work/space/cursor_settled.obj"

echo "lion-poses 01 -> 05, head scaled by 1 + t"
"$build/examples/constrained_scaling" --centre 0,0.8,0.55 --radius 0.2 -o "$work/scaled" \
  "$data/lion-poses/01.obj" "$data/lion-poses/05.obj"
"$build/render_filmstrip" --view 60,15 --width 320 --height 320 --labels "t=0,t=0.25,t=0.5,t=0.75,t=1" \
  -o "$out/constrained_scaling_lion.png" "$data/lion-poses/01.obj" "$work"/scaled/scaled_{25,50,75,100}.obj
echo "figures written to $out"

#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# The compile time of a small user program, examples/minimal.cpp, against a CGAL-only
# program that reads and writes a mesh (benchmark/cgal_read_write.cpp): each compiled and
# linked REPS times (default 3), one compile at a time, alternating, with g++ -O3; prints
# the median user CPU time of each and their ratio.
#   benchmark/compile_time.sh [REPS]
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-3}
cxx=${CXX:-g++}
flags=(-std=c++17 -O3 -DNDEBUG -DCGAL_EIGEN3_ENABLED -I/usr/include/eigen3 -Iinclude)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for ((r = 0; r < reps; ++r)); do
  for program in benchmark/cgal_read_write.cpp examples/minimal.cpp; do
    name=$(basename "$program" .cpp)
    /usr/bin/time -f "%U" -o "$work/time" "$cxx" "${flags[@]}" "$program" -o "$work/$name" -lgmp -lmpfr
    cat "$work/time" >> "$work/$name.times"
  done
done
median() { sort -n "$1" | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
baseline=$(median "$work/cgal_read_write.times")
minimal=$(median "$work/minimal.times")
echo "g++ -O3, user CPU seconds, median of $reps: cgal_read_write $baseline s, minimal $minimal s," \
     "ratio $(awk -v a="$minimal" -v b="$baseline" 'BEGIN {printf "%.2f", a / b}')"

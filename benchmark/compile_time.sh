#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# The compile time of a small user program, examples/minimal.cpp, against a CGAL-only
# program that reads and writes a mesh (benchmark/cgal_read_write.cpp): each compiled and
# linked REPS times (default 3), one compile at a time, in turn, with g++ -O3. minimal.cpp is
# built header-only and against the compiled library (src/Shape_interpolation.cpp, compiled
# once first: its own time is printed too). Prints the median user CPU time of each and the
# ratios to the CGAL-only program.
#   benchmark/compile_time.sh [REPS]
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-3}
cxx=${CXX:-g++}
flags=(-std=c++17 -O3 -DNDEBUG -DCGAL_EIGEN3_ENABLED -I/usr/include/eigen3 -Iinclude)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
timed() { # NAME COMMAND...: runs COMMAND, appends its user CPU seconds to $work/NAME.times
  local name=$1
  shift
  /usr/bin/time -f "%U" -o "$work/time" "$@"
  cat "$work/time" >> "$work/$name.times"
}
timed library "$cxx" "${flags[@]}" -c src/Shape_interpolation.cpp -o "$work/library.o"
for ((r = 0; r < reps; ++r)); do
  timed cgal_read_write "$cxx" "${flags[@]}" benchmark/cgal_read_write.cpp -o "$work/cgal_read_write" -lgmp -lmpfr
  timed header_only "$cxx" "${flags[@]}" examples/minimal.cpp -o "$work/minimal" -lgmp -lmpfr
  timed compiled "$cxx" "${flags[@]}" -DSHAPE_INTERPOLATION_COMPILED_LIBRARY examples/minimal.cpp "$work/library.o" \
    -o "$work/minimal_compiled" -lgmp -lmpfr
done
median() { sort -n "$work/$1.times" | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
ratio() { awk -v a="$(median "$1")" -v b="$(median cgal_read_write)" 'BEGIN {printf "%.2f", a / b}'; }
echo "g++ -O3, user CPU seconds, median of $reps: cgal_read_write $(median cgal_read_write) s;" \
     "minimal header-only $(median header_only) s (ratio $(ratio header_only));" \
     "minimal with the compiled library $(median compiled) s (ratio $(ratio compiled));" \
     "the compiled library itself $(median library) s, once"

#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Builds the libFuzzer harness test/fuzz/fuzz_interpolation.cpp with Clang in build-fuzz and
# runs it for SECONDS (default 60) on a copy of the seed corpus test/fuzz/corpus.
# Exits non-zero on a finding; the input is then in build-fuzz/findings/.
# usage: scripts/run_fuzzer.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}

if ! command -v clang++ >/dev/null; then
  sudo=""
  if [ "$(id -u)" != 0 ]; then sudo=sudo; fi
  $sudo apt-get update
  $sudo apt-get install -y clang
fi

CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSHAPE_INTERPOLATION_BUILD_FUZZER=ON -DSHAPE_INTERPOLATION_BUILD_TESTS=OFF \
  -DSHAPE_INTERPOLATION_BUILD_EXAMPLES=OFF -DSHAPE_INTERPOLATION_BUILD_BENCHMARKS=OFF
cmake --build build-fuzz --target fuzz_interpolation -j"$(nproc)"

# The working corpus grows across runs; the committed seeds are copied in every time.
mkdir -p build-fuzz/corpus build-fuzz/findings
cp test/fuzz/corpus/* build-fuzz/corpus/
build-fuzz/test/fuzz/fuzz_interpolation -max_total_time="$seconds" -max_len=4096 -timeout=30 \
  -rss_limit_mb=2048 -print_final_stats=1 -dict=test/fuzz/mesh.dict \
  -artifact_prefix=build-fuzz/findings/ build-fuzz/corpus

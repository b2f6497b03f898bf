#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Builds the libFuzzer harnesses test/fuzz/fuzz_interpolation.cpp and fuzz_readers.cpp with
# Clang in build-fuzz and runs them for SECONDS (default 60) in all, half each, on copies of
# their seed corpora test/fuzz/corpus and test/fuzz/readers_corpus.
# Exits non-zero on a finding; the input is then in build-fuzz/findings/.
# usage: scripts/run_fuzzer.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
readers_seconds=$((seconds / 2))
interpolation_seconds=$((seconds - readers_seconds))

if ! command -v clang++ >/dev/null; then
  sudo=""
  if [ "$(id -u)" != 0 ]; then sudo=sudo; fi
  $sudo apt-get update
  $sudo apt-get install -y clang
fi

CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSHAPE_INTERPOLATION_BUILD_FUZZER=ON -DSHAPE_INTERPOLATION_BUILD_TESTS=OFF \
  -DSHAPE_INTERPOLATION_BUILD_EXAMPLES=OFF -DSHAPE_INTERPOLATION_BUILD_BENCHMARKS=OFF
cmake --build build-fuzz --target fuzz_interpolation fuzz_readers -j"$(nproc)"

# The working corpora grow across runs; the committed seeds are copied in every time.
mkdir -p build-fuzz/corpus build-fuzz/readers_corpus build-fuzz/findings
cp test/fuzz/corpus/* build-fuzz/corpus/
cp test/fuzz/readers_corpus/* build-fuzz/readers_corpus/
build-fuzz/test/fuzz/fuzz_interpolation -max_total_time="$interpolation_seconds" -max_len=4096 -timeout=30 \
  -rss_limit_mb=2048 -print_final_stats=1 -dict=test/fuzz/mesh.dict \
  -artifact_prefix=build-fuzz/findings/ build-fuzz/corpus
build-fuzz/test/fuzz/fuzz_readers -max_total_time="$readers_seconds" -max_len=4096 -timeout=10 \
  -rss_limit_mb=512 -print_final_stats=1 -dict=test/fuzz/readers.dict \
  -artifact_prefix=build-fuzz/findings/readers- build-fuzz/readers_corpus

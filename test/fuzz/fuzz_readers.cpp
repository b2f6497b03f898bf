// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// libFuzzer harness: read_pose()'s OBJ, OFF and PLY readers and parse_key_frames() on
// arbitrary bytes (layout in Fuzz_input.h). Invalid_input is an acceptable outcome; any
// other exception, a mesh larger than its input, a crash, a sanitizer report or a leak
// fails the run. Run with scripts/run_fuzzer.sh.

#include "Fuzz_input.h"

#include <cstddef>
#include <cstdint>

// UBSan reports abort.
extern "C" const char* __ubsan_default_options()
{
  return "halt_on_error=1:print_stacktrace=1";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  return Shape_interpolation::fuzz::guarded_fuzz_input("fuzz_readers",
                                                       [&] { Shape_interpolation::fuzz::run_reader(data, size); });
}

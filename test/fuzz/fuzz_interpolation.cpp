// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// libFuzzer harness: two small meshes and a weight (layout in Fuzz_input.h) through
// preprocessing and interpolate(). Invalid_input and Numerical_failure are acceptable
// outcomes; any other exception, a frame with a non-finite coordinate, a crash or a
// sanitizer report is a finding. Run with scripts/run_fuzzer.sh.

#include "Fuzz_input.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>

// UBSan reports abort.
extern "C" const char* __ubsan_default_options()
{
  return "halt_on_error=1:print_stacktrace=1";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  namespace SF = Shape_interpolation::fuzz;
  return SF::guarded_fuzz_input("fuzz_interpolation", [&] {
    const SF::Outcome outcome = SF::run(data, size);
    if(outcome == SF::Outcome::Bad_result)
    {
      std::fprintf(stderr, "fuzz_interpolation: %s\n", SF::outcome_name(outcome));
      __builtin_trap();
    }
  });
}

// SPDX-License-Identifier: LGPL-3.0-or-later
// Must not compile: the named parameter registration_policy, chained after another, given a
// string instead of a policy object. The test named_parameter_chain_type_message checks
// that the compiler's first error is the library's sentence and that the whole error output
// is short.
#include <Shape_interpolation/Named_parameters.h>

int main()
{
  namespace SIP = Shape_interpolation::parameters;
  const auto np = SIP::patches_per_node(8).registration_policy("identity");
  (void)np;
  return 0;
}

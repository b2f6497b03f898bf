// SPDX-License-Identifier: LGPL-3.0-or-later
// Must not compile: a type that is not a FaceGraph given as the mesh type. The test
// concept_check_message checks that the compiler's first error is the library's sentence.
#include <Shape_interpolation/Multiscale_interpolation.h>

#include <vector>

struct Not_a_mesh
{
  std::vector<double> coordinates;
};

int main()
{
  std::vector<Not_a_mesh> poses(2);
  Shape_interpolation::Multiscale_interpolation<> interpolation(poses);
  return 0;
}

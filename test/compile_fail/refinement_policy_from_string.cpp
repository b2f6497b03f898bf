// SPDX-License-Identifier: LGPL-3.0-or-later
// Must not compile: the named parameter refinement_policy given a method's name instead of a
// policy object. The test named_parameter_type_message checks that the compiler's first
// error is the library's sentence, which says how to convert the name, and that the whole
// error output is short.
#include <Shape_interpolation/Multiscale_interpolation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

int main()
{
  typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;
  std::vector<Mesh> poses(2);
  Shape_interpolation::Multiscale_interpolation<> interpolation(
    poses, Shape_interpolation::parameters::refinement_policy("wedge"));
  return 0;
}

// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_MULTISCALE_INTERPOLATION_H
#define SHAPE_INTERPOLATION_MULTISCALE_INTERPOLATION_H

/// \file Multiscale_interpolation.h
/// The multi-scale interpolation pipeline (Winkler, Drieseberg, Alexa and Hormann 2010)
/// and its one-shot function.

#include <Shape_interpolation/Blending/Length_preserving.h>
#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Hierarchy/Patch_hierarchy.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Intrinsic/Pose_weights.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Mesh/internal/Face_graph_check.h>
#include <Shape_interpolation/Mesh/internal/Face_graph_io.h>
#include <Shape_interpolation/Mesh/internal/Thin_poses.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Pipeline/internal/Multiscale_pipeline.h>
#include <Shape_interpolation/Pipeline/internal/Policy_from_parameters.h>
#include <Shape_interpolation/Refinement/Selectable_refinement.h>
#include <Shape_interpolation/Registration/Williams_bennamoun.h>
#include <Shape_interpolation/Shape_space/Interpolation_path.h>
#include <Shape_interpolation/Timings.h>
#include <Shape_interpolation/internal/Parallel_for.h>

#include <CGAL/Default.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cstddef>
#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

namespace Shape_interpolation {

namespace internal {

// The mesh's internal vertex point map type, only named when no other map is given.
template <class TriangleMesh>
struct Const_vertex_point_map
{
  typedef typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type type;
};

} // namespace internal

/// \ingroup PkgShapeInterpolationRef
/// The default sparse solver: Eigen's `SimplicialLDLT` behind CGAL's
/// `SparseLinearAlgebraWithFactorTraits_d` interface.
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> >
  Default_solver_traits;

/// \ingroup PkgShapeInterpolationRef
/// Multi-scale interpolation of k >= 2 poses of one triangle mesh (paper sections 3-3.4).
///
/// Preprocessing (the constructor) computes the edge lengths and dihedral angles of every
/// pose, splits each connected component into a hierarchy of overlapping patches, and
/// factors the blending system of every inner node. Each call of `interpolate()` then
/// blends lengths and angles with the given weights, builds the leaves, registers and
/// blends children into parents bottom-up, and places each root rigidly onto the linear
/// blend of the poses, so that weights (1, 0, ...) return pose 1 in place. Unless the
/// refinement is `Refinement_method::None`, the result and the linear blend of the poses
/// (always a valid candidate) then each get one refinement iteration towards the minimum
/// of the intrinsic energy (`intrinsic_energy()`), and the one of lower energy gets the
/// full refinement. Every stage works on the poses multiplied by the power of two (an exact
/// scaling) that brings their largest coordinate magnitude into [0.5, 1), and the frames
/// are scaled back, so that results do not depend on the poses' size.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` whose faces
///         are triangles (checked), e.g. `CGAL::Surface_mesh`, `CGAL::Polyhedron_3` or
///         OpenMesh's `TriMesh_ArrayKernelT` through CGAL's adapter. Of these concepts the
///         library uses only `vertices(g)`, `num_vertices(g)`, `faces(g)` (ranges with
///         `first`/`second`, as `CGAL::Iterator_range`), `halfedge(f, g)`, `next(h, g)`,
///         `target(h, g)`, the vertex index map of `CGAL::get_initialized_vertex_index_map()`,
///         and, unless point maps are given, the internal `CGAL::vertex_point` map; the test
///         suite `genericity` runs on a structure that has nothing else. Writing a frame into
///         a mesh also needs a writable point map.
/// \tparam Registration a model of `MultiRegistration`; `Default` is `Williams_bennamoun_registration`
///         (also: `Sequential_procrustes_registration`, `Alternating_procrustes_registration`).
/// \tparam Blending a model of `Blending`; `Default` is `Length_preserving_blending<SolverTraits>`
///         (also: `Edge_least_squares_blending<S>`, `Vertex_averaging_blending`).
/// \tparam SolverTraits a model of `SparseLinearAlgebraWithFactorTraits_d`, the solver of the
///         default blending; `Default` is `Default_solver_traits`. One object is
///         default-constructed per node. A `Blending` of your own names its solver itself:
///         giving both does not compile.
/// \tparam VertexPointMap vertex point map of the poses; `Default` is the internal one.
/// \tparam Refinement a model of `Refinement`; `Default` is `Selectable_refinement`.
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`. In parallel (TBB; link `CGAL::TBB_support`),
///         the leaves, the nodes of each level and the per-node preprocessing run
///         concurrently, and `interpolate_frames()` runs its frames concurrently. The results
///         are the same. `Parallel_multiscale_interpolation<Mesh>` is the parallel default.
///
/// Each policy object is the one passed as a named parameter (`registration_policy`,
/// `blending_policy`, `refinement_policy`), else the one its class builds from the named
/// parameters with `static Policy from_named_parameters(const NamedParameters&)` when it
/// has that function (the library's `Williams_bennamoun_registration` reads
/// `registration_sweeps` and `registration_start`, `Alternating_procrustes_registration`
/// `registration_sweeps`, `Selectable_refinement` `refinement` and
/// `refinement_iterations`), else the default-constructed one. A parameter given to a
/// policy that cannot read it does not compile.
///
/// Numerics run in `double`: points of any CGAL kernel (inexact, exact, float) are
/// converted with `CGAL::to_double` and written back through the point type's
/// (x, y, z) constructor. So the frames of `Simple_cartesian<float>` poses equal those of
/// double poses with the same values, and writing them into float points rounds them by
/// at most a float's relative precision (6e-8); `Epeck` results are written back exactly
/// (test suite `genericity`).
///
/// Thread safety: after construction every member function is `const` and may be called
/// from several threads at once.
template <class TriangleMesh, class Registration = CGAL::Default, class Blending = CGAL::Default,
          class SolverTraits = CGAL::Default, class VertexPointMap = CGAL::Default,
          class Refinement = CGAL::Default, class ConcurrencyTag = CGAL::Sequential_tag>
class Multiscale_interpolation
{
  static_assert(internal::is_face_graph<TriangleMesh>::value, SHAPE_INTERPOLATION_FACE_GRAPH_MESSAGE);
  static_assert(std::is_same<SolverTraits, CGAL::Default>::value || std::is_same<Blending, CGAL::Default>::value,
                "SolverTraits is the solver of the default blending only: give the solver to your Blending instead");

public:
  /// \name Types
  /** @{ */
  /// The mesh type of the poses.
  typedef TriangleMesh Triangle_mesh;
  /// The sparse solver (`SolverTraits`, or `Default_solver_traits`).
  typedef typename CGAL::Default::Get<SolverTraits, Default_solver_traits>::type Solver_traits;
  /// The registration policy (`Registration`, or `Williams_bennamoun_registration`).
  typedef typename CGAL::Default::Get<Registration, Williams_bennamoun_registration>::type Registration_policy;
  /// The blending policy (`Blending`, or `Length_preserving_blending<Solver_traits>`).
  typedef typename CGAL::Default::Get<Blending, Length_preserving_blending<Solver_traits> >::type Blending_policy;
  /// The refinement policy (`Refinement`, or `Selectable_refinement`).
  typedef typename CGAL::Default::Get<Refinement, Selectable_refinement>::type Refinement_policy;
  /// The concurrency tag (`CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  /// `CGAL::Parallel_if_available_tag`).
  typedef ConcurrencyTag Concurrency_tag;
  /// The vertex point map of the poses (`VertexPointMap`, or the mesh's internal one).
  typedef typename CGAL::Default::Lazy_get<VertexPointMap, internal::Const_vertex_point_map<TriangleMesh> >::type
    Vertex_point_map;
  /// The point type of the poses.
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point_3;
  /// @}

  /// Preprocesses `poses` (k >= 2 meshes with identical combinatorics: the same numbers
  /// of vertices and faces, and face i made of the same vertex indices in every pose).
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{the point of each vertex of each pose: one map read for every
  ///                           pose, so the poses' vertex descriptors must differ from mesh to
  ///                           mesh (`CGAL::Polyhedron_3` handles do; `CGAL::Surface_mesh` indices
  ///                           do not, and are refused: poses that are point maps of one mesh
  ///                           take the constructor below)}
  ///     \cgalParamType{`Vertex_point_map`}
  ///     \cgalParamDefault{`get(CGAL::vertex_point, pose)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{patches_per_node}
  ///     \cgalParamDescription{seed patches per split (m of the paper); patches of fewer faces are leaves}
  ///     \cgalParamType{`int`, at least 2}
  ///     \cgalParamDefault{`Patch_hierarchy_settings::defaults_for()`: 6 (the paper's), or 24 on
  ///                       refined meshes of 20,000 faces or more}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{leaf_faces}
  ///     \cgalParamDescription{patches of fewer faces than this (or than `patches_per_node`) are
  ///                           leaves; larger leaves mean fewer nodes and faster frames, and the
  ///                           refinement mostly recovers the quality (`doc/benchmarks.md` has
  ///                           eight settings on three meshes; `patches_per_node(24)` with
  ///                           `leaf_faces(384)` is its fast setting)}
  ///     \cgalParamType{`int`, at least 0}
  ///     \cgalParamDefault{`Patch_hierarchy_settings::defaults_for()`: 0 (leaves of fewer than
  ///                       `patches_per_node` faces, as in the paper), or 192 on refined meshes of 20,000
  ///                       faces or more}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{random_seed}
  ///     \cgalParamDescription{seed of the random seed faces; equal seeds give bit-identical results}
  ///     \cgalParamType{`unsigned int`}
  ///     \cgalParamDefault{0}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{registration_sweeps}
  ///     \cgalParamDescription{sweeps of `Williams_bennamoun_registration` or `Alternating_procrustes_registration`}
  ///     \cgalParamType{`int`, at least 0}
  ///     \cgalParamDefault{4}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{registration_start}
  ///     \cgalParamDescription{start of `Williams_bennamoun_registration`}
  ///     \cgalParamType{`Registration_start`}
  ///     \cgalParamDefault{`Registration_start::Spanning_tree`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{registration_policy}
  ///     \cgalParamDescription{the registration policy object (then `registration_sweeps` and
  ///                           `registration_start` are not read)}
  ///     \cgalParamType{`Registration_policy`}
  ///     \cgalParamDefault{`Registration_policy::from_named_parameters(np)` if the policy has it,
  ///                       else `Registration_policy()`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{blending_policy}
  ///     \cgalParamDescription{the blending policy object}
  ///     \cgalParamType{`Blending_policy`}
  ///     \cgalParamDefault{`Blending_policy::from_named_parameters(np)` if the policy has it,
  ///                       else `Blending_policy()`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{refinement}
  ///     \cgalParamDescription{the method of `Selectable_refinement`}
  ///     \cgalParamType{`Refinement_method`}
  ///     \cgalParamDefault{`Refinement_method::Wedge_then_gauss_newton`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{refinement_iterations}
  ///     \cgalParamDescription{the iteration count K of `Selectable_refinement`: wedge iterations
  ///                           (solves for Gauss-Newton); the combined methods add up to ceil(K / 2)
  ///                           Gauss-Newton solves or localized rounds}
  ///     \cgalParamType{`int`, at least 0}
  ///     \cgalParamDefault{the method's default: 20 for the combined methods, 10 for the wedge, 5
  ///                       for Gauss-Newton}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{refinement_policy}
  ///     \cgalParamDescription{the refinement policy object (then `refinement` and
  ///                           `refinement_iterations` are not read)}
  ///     \cgalParamType{`Refinement_policy`}
  ///     \cgalParamDefault{`Refinement_policy::from_named_parameters(np)` if the policy has it,
  ///                       else `Refinement_policy()`}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \throws Invalid_input for fewer than two poses, an empty mesh, a mesh whose vertex
  ///         indices are not 0, ..., n - 1 (a `CGAL::Surface_mesh` with removed elements
  ///         that were not collected), a `vertex_point_map` that cannot tell the poses apart
  ///         (see above), a non-triangle face, a non-finite coordinate, a largest
  ///         coordinate magnitude outside [1e-150, 1e50] (within it, the results do not
  ///         depend on the scale), poses with different combinatorics, a non-manifold or
  ///         inconsistently oriented edge, an edge of zero length in every pose, poses that
  ///         are all too thin (in every pose more than 10 % of the faces have a height below
  ///         2e-7 times their longest edge; manual, "Input requirements"), or an invalid
  ///         parameter value.
  /// \throws Numerical_failure if a node system cannot be factored.
  template <class PoseRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Multiscale_interpolation(const PoseRange& poses,
                                    const NamedParameters& np = CGAL::parameters::default_values())
    : m_pipeline(make_pipeline(poses, np))
  {
  }

  /// Preprocesses the poses given as several vertex point maps of one mesh (a user whose
  /// poses are position properties of one mesh): pose p is `mesh` with the points of
  /// `pose_maps[p]`. Named parameters as for the other constructor, except
  /// `vertex_point_map`, which is not used.
  /// \throws Invalid_input for fewer than two maps, and as the other constructor.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  Multiscale_interpolation(const TriangleMesh& mesh, const std::vector<Vertex_point_map>& pose_maps,
                           const NamedParameters& np = CGAL::parameters::default_values())
    : m_pipeline(make_pipeline_from_maps(mesh, pose_maps, np))
  {
  }

  /// Number of poses.
  std::size_t number_of_poses() const { return m_pipeline.poses().size(); }
  /// Number of vertices of every pose.
  std::size_t number_of_vertices() const { return m_pipeline.connectivity().number_of_vertices(); }
  /// The patch hierarchy.
  const Patch_hierarchy& hierarchy() const { return m_pipeline.hierarchy(); }
  /// Times of the preprocessing stages.
  const Preprocessing_timings& preprocessing_timings() const { return m_pipeline.preprocessing_timings(); }
  /// The refinement policy the frames are refined with.
  const Refinement_policy& refinement() const { return m_pipeline.refinement(); }
  /// The refinement policy's state, prepared for `connectivity()` by the preprocessing: with
  /// `refinement()`, what paths and cursors continue frames with (`Refinement` concept),
  /// and the start of one's own refinement of `unrefined_frame()`. Its positions and target
  /// lengths are those of the poses scaled by `2^-normalisation_exponent()`.
  const typename Refinement_policy::State& refinement_state() const { return m_pipeline.refinement_state(); }
  /// The binary exponent e of the poses' largest coordinate magnitude: every stage works on
  /// the poses multiplied by 2^-e (an exact scaling), so that results do not depend on the
  /// poses' size.
  int normalisation_exponent() const { return m_pipeline.exponent(); }

  /// The interpolated positions, one row per vertex in the order of `vertices(pose 1)`.
  /// The weights of a pose (1 for pose p, 0 for the others) give pose p's positions exactly,
  /// whatever its geometry (degenerate faces and edges too): the minimum of the energy there.
  /// \param weights one weight per pose, summing to 1; values outside [0, 1] extrapolate.
  /// \param timings if not null, receives the times of the frame's stages (all zero for the
  ///        weights of a pose).
  /// \throws Invalid_input if the weights do not match the poses or do not sum to 1.
  Point_matrix interpolate(const std::vector<double>& weights, Frame_timings* timings = nullptr) const
  {
    check_weights(weights, number_of_poses());
    return frame_of(weights, timings);
  }

  /// The hierarchy's frame of `weights` before the refinement policy (and the choice of its
  /// start) runs: what `interpolate()` returns with `Refinement_method::None`. For
  /// ablations, and as a start of one's own refinement.
  /// \throws Invalid_input as `interpolate()`.
  Point_matrix unrefined_frame(const std::vector<double>& weights) const
  {
    check_weights(weights, number_of_poses());
    Point_matrix out;
    m_pipeline.interpolate(weights, {}, out, nullptr, false);
    return out;
  }

  /// `interpolate(weights)`, with the start its refinement policy ran from: the hierarchy's
  /// frame or the linear blend of the poses, whichever has the lower energy after the
  /// policy's `probe()`, as it was after that probe. For a policy that is not enabled the
  /// start is the hierarchy's frame (the result); for the weights of a pose it is the pose.
  /// A continuation that follows the policy's corrections (`Interpolation_cursor`) starts
  /// from it.
  /// \param weights as for `interpolate()`.
  /// \param start receives the start, in the poses' units and placement.
  /// \throws Invalid_input as `interpolate()`.
  Point_matrix interpolate_with_start(const std::vector<double>& weights, Point_matrix& start) const
  {
    check_weights(weights, number_of_poses());
    if(is_pose(weights))
      return start = frame_of(weights, nullptr);
    Point_matrix out;
    m_pipeline.interpolate(weights, {}, out, nullptr, true, &start);
    return out;
  }

  /// The interpolated positions of a constrained frame (paper section 3.2 and figure 12): the
  /// blended target length of edge e is multiplied by `edge_length_scales[e]` before the
  /// frame is built, so a region whose edges all get the factor s grows by s while the
  /// rest keeps its blended lengths. The factors may depend on the weights (e.g. 1 + t);
  /// `edge_length_scales()` makes them from a property map on a mesh's edges.
  /// \param weights one weight per pose, summing to 1, as for `interpolate()`.
  /// \param edge_length_scales one factor in [1e-6, 1e6] (the supported range) per edge,
  ///        indexed as `connectivity()` numbers edges.
  /// \param timings if not null, receives the times of the frame's stages.
  /// \throws Invalid_input as `interpolate()`, or if there is not one factor in [1e-6, 1e6]
  ///         per edge.
  Point_matrix interpolate_scaled(const std::vector<double>& weights, const std::vector<double>& edge_length_scales,
                                  Frame_timings* timings = nullptr) const
  {
    check_weights(weights, number_of_poses());
    check_edge_length_scales(edge_length_scales);
    Point_matrix out;
    m_pipeline.interpolate(weights, edge_length_scales, out, timings);
    return out;
  }

  /// The values of `edge_scale_map` (a readable property map from the edge descriptors of
  /// `mesh` to values convertible to `double`) indexed as `connectivity()` numbers edges,
  /// for `interpolate_scaled()` and `targets()`. `mesh` must have the poses' faces in the
  /// order of the first pose (typically it is a copy of it); it needs `edge(h, mesh)`
  /// besides the graph functions listed in the class description.
  /// \throws Invalid_input if `mesh`'s faces differ from the poses'.
  template <class FaceGraph, class EdgeScaleMap>
  std::vector<double> edge_length_scales(const FaceGraph& mesh, EdgeScaleMap edge_scale_map) const
  {
    return internal::read_edge_values(mesh, edge_scale_map, connectivity(), "the scaled mesh");
  }

  /// Writes the interpolated positions into `out`, which must have the poses' vertices
  /// (typically a copy of the first pose); its faces are not touched.
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{the point map of `out` written to}
  ///     \cgalParamDefault{`get(CGAL::vertex_point, out)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{edge_length_scale}
  ///     \cgalParamDescription{a factor per edge of `out` multiplying its blended target length
  ///                           (see `interpolate_scaled()`); `out` must then have the poses' faces}
  ///     \cgalParamType{a readable property map from `edge_descriptor` of `OutputMesh` to a positive `double`}
  ///     \cgalParamDefault{no scaling}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  /// \throws Invalid_input as the other overloads, or if `out` has another vertex count.
  template <class OutputMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
  void interpolate(const std::vector<double>& weights, OutputMesh& out,
                   const NamedParameters& np = CGAL::parameters::default_values(),
                   Frame_timings* timings = nullptr) const
  {
    Point_matrix x;
    if constexpr(CGAL::parameters::is_default_parameter<NamedParameters, internal_np::edge_length_scale_t>::value)
      x = interpolate(weights, timings);
    else
      x = interpolate_scaled(
        weights, edge_length_scales(out, CGAL::parameters::get_parameter(np, internal_np::edge_length_scale)), timings);
    internal::write_points(out, CGAL::parameters::choose_parameter(
                                  CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                  get(CGAL::vertex_point, out)),
                           x);
  }

  /// The frames of the weight vectors `weights`, in order, as one animation. By default
  /// they are taken from one coherent path through them (`Interpolation_path` along
  /// `Weight_path::through(weights)`, with a sample at every weight vector and at least
  /// `Interpolation_path::default_samples` samples, as many as
  /// `Path_settings::max_sample_coordinates` allows: beyond, the frames between samples are
  /// the path's blends), so that neighbouring frames never jump between minima of the
  /// energy; a single weight vector gets `interpolate()`.
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{independent_frames}
  ///     \cgalParamDescription{solve every frame on its own by `interpolate()` (in parallel
  ///       with a parallel `ConcurrencyTag`) instead of along one path}
  ///     \cgalParamType{`bool`}
  ///     \cgalParamDefault{`false`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{path_settings}
  ///     \cgalParamDescription{see `Interpolation_path` (its `Path_settings::samples` is replaced)}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{path_polish_solves}
  ///     \cgalParamDescription{see `Interpolation_path`}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \throws Invalid_input as `interpolate()`, before any frame is made.
  /// \throws Numerical_failure as `Interpolation_path`.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  std::vector<Point_matrix> interpolate_frames(const std::vector<std::vector<double> >& weights,
                                               const NamedParameters& np = CGAL::parameters::default_values()) const
  {
    for(const std::vector<double>& w : weights)
      check_weights(w, number_of_poses());
    const bool independent = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::independent_frames), false);
    std::vector<Point_matrix> frames(weights.size());
    if(independent || weights.size() < 2)
    {
      internal::for_each_index<ConcurrencyTag>(weights.size(), [&](std::size_t i) {
        frames[i] = frame_of(weights[i], nullptr);
      });
      return frames;
    }
    typedef Interpolation_path<Multiscale_interpolation> Path;
    const std::size_t steps = weights.size() - 1;
    const std::size_t per_step = (Path::default_samples - 2) / steps + 1; // at least default_samples in all
    const std::size_t most_samples = Path_settings::max_sample_coordinates / (3 * number_of_vertices());
    // The caller's parameters (path_settings, path_polish_solves) with the number of samples in front.
    const Named_function_parameters<std::size_t, internal_np::path_samples_t, NamedParameters> path_np(
      (std::min)(per_step * steps + 1, most_samples), np);
    const Path path(*this, Weight_path::through(weights), path_np);
    for(std::size_t i = 0; i < weights.size(); ++i)
      frames[i] = path.frame(static_cast<double>(i));
    return frames;
  }

  /// The linear blend of the poses' vertex positions (a reference and a fallback).
  Point_matrix linear_blend(const std::vector<double>& weights) const
  {
    check_weights(weights, number_of_poses());
    return m_pipeline.linear_blend(weights);
  }

  /// The blended intrinsic targets (edge lengths, dihedral angles) of `weights`.
  Intrinsic_targets targets(const std::vector<double>& weights) const
  {
    check_weights(weights, number_of_poses());
    return m_pipeline.targets(weights, {});
  }

  /// The targets of the constrained frame of `interpolate_scaled()`: the blended lengths
  /// multiplied by `edge_length_scales`. \throws Invalid_input as `interpolate_scaled()`.
  Intrinsic_targets targets(const std::vector<double>& weights, const std::vector<double>& edge_length_scales) const
  {
    check_weights(weights, number_of_poses());
    check_edge_length_scales(edge_length_scales);
    return m_pipeline.targets(weights, edge_length_scales);
  }

  /// The indexed connectivity the pipeline runs on.
  const Triangle_connectivity& connectivity() const { return m_pipeline.connectivity(); }
  /// The poses' positions, one matrix per pose.
  const std::vector<Point_matrix>& pose_points() const { return m_pipeline.poses(); }

private:
  typedef internal::Multiscale_pipeline<Registration_policy, Blending_policy, Refinement_policy, ConcurrencyTag>
    Pipeline;

  // The frame of checked weights: for the weights of a pose that pose, else the pipeline's.
  // Whether `weights` are those of a pose (1 for one pose, 0 for the others).
  static bool is_pose(const std::vector<double>& weights)
  {
    return std::count(weights.begin(), weights.end(), 1.) == 1 &&
           std::count(weights.begin(), weights.end(), 0.) + 1 == std::ptrdiff_t(weights.size());
  }

  Point_matrix frame_of(const std::vector<double>& weights, Frame_timings* timings) const
  {
    if(is_pose(weights))
    {
      const auto pose = std::find(weights.begin(), weights.end(), 1.);
      if(timings != nullptr)
        *timings = Frame_timings();
      return m_pipeline.poses()[static_cast<std::size_t>(pose - weights.begin())];
    }
    Point_matrix out;
    m_pipeline.interpolate(weights, {}, out, timings);
    return out;
  }

  template <class PoseRange, class NamedParameters>
  static Pipeline make_pipeline(const PoseRange& poses, const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    const std::size_t k = static_cast<std::size_t>(std::distance(std::begin(poses), std::end(poses)));
    if(k < 2)
      throw Invalid_input("at least two poses are needed, got " + std::to_string(k));

    std::vector<Point_matrix> points(k);
    std::vector<std::array<int, 3> > faces0, faces;
    std::size_t p = 0;
    const TriangleMesh& first = *std::begin(poses);
    for(const TriangleMesh& pose : poses)
    {
      const Vertex_point_map vpm =
        choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                         CGAL::get_const_property_map(CGAL::vertex_point, pose));
      const std::string name = "pose " + std::to_string(p + 1);
      if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, CGAL::internal_np::vertex_point_t>::value)
        if(&pose != &first && vertices(pose).begin() != vertices(pose).end() &&
           vertices(first).begin() != vertices(first).end() && *vertices(pose).begin() == *vertices(first).begin())
          throw Invalid_input(name + ": one vertex_point_map is given for several meshes whose vertex descriptors "
                                     "are equal (as indices are), so it would read the same points for every "
                                     "pose; give every pose its points in its own mesh, or use the constructor "
                                     "taking one mesh and one point map per pose");
      internal::read_face_graph(pose, vpm, name, p == 0 ? faces0 : faces, points[p]);
      if(p > 0)
        check_same_combinatorics(faces0, faces, points[0].rows(), points[p].rows(), name);
      ++p;
    }
    return assemble(std::move(points), std::move(faces0), np);
  }

  template <class NamedParameters>
  static Pipeline make_pipeline_from_maps(const TriangleMesh& mesh, const std::vector<Vertex_point_map>& pose_maps,
                                          const NamedParameters& np)
  {
    if(pose_maps.size() < 2)
      throw Invalid_input("at least two vertex point maps are needed, got " + std::to_string(pose_maps.size()));
    std::vector<Point_matrix> points(pose_maps.size());
    std::vector<std::array<int, 3> > faces;
    for(std::size_t p = 0; p < pose_maps.size(); ++p)
      internal::read_face_graph(mesh, pose_maps[p], "pose " + std::to_string(p + 1), faces, points[p]);
    return assemble(std::move(points), std::move(faces), np);
  }

  // The pipeline of poses read into `points` (one matrix per pose) with faces `faces`.
  template <class NamedParameters>
  static Pipeline assemble(std::vector<Point_matrix> points, std::vector<std::array<int, 3> > faces,
                           const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Refinement_policy refinement =
      internal::make_policy<Refinement_policy, internal_np::refinement_policy_t, internal_np::refinement_t,
                            internal_np::refinement_iterations_t>(np, internal_np::refinement_policy);
    const Patch_hierarchy_settings defaults =
      Patch_hierarchy_settings::defaults_for(faces.size(), refinement.is_enabled());
    const int m = choose_parameter(get_parameter(np, internal_np::patches_per_node), defaults.patches_per_node);
    internal::require_at_least("patches_per_node", m, 2);
    const int leaf_faces = choose_parameter(get_parameter(np, internal_np::leaf_faces), defaults.leaf_faces);
    internal::require_at_least("leaf_faces", leaf_faces, 0);
    const unsigned int seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
    check_magnitude(points);
    internal::check_not_too_thin(points, faces);
    Registration_policy registration =
      internal::make_policy<Registration_policy, internal_np::registration_policy_t, internal_np::registration_sweeps_t,
                            internal_np::registration_start_t>(np, internal_np::registration_policy);
    Blending_policy blending =
      internal::make_policy<Blending_policy, internal_np::blending_policy_t>(np, internal_np::blending_policy);
    Triangle_connectivity connectivity(static_cast<std::size_t>(points[0].rows()), std::move(faces));
    Stopwatch clock;
    Patch_hierarchy hierarchy(connectivity, m, seed, leaf_faces);
    const double hierarchy_ms = clock.lap();
    return Pipeline(std::move(connectivity), std::move(points), std::move(hierarchy), hierarchy_ms, registration,
                    blending, refinement);
  }

  // The poses' largest coordinate magnitude must lie in the supported range (or be 0, which
  // Intrinsic_coordinates refuses as edges of zero length).
  static void check_magnitude(const std::vector<Point_matrix>& points)
  {
    const double largest = internal::largest_finite_magnitude(points);
    if(largest > 0 && largest < internal::min_coordinate_magnitude)
      throw Invalid_input("the poses' largest coordinate magnitude is " + internal::key_number(largest) +
                          ", below the supported range [1e-150, 1e50]");
  }

  void check_edge_length_scales(const std::vector<double>& scales) const
  {
    if(scales.size() != connectivity().number_of_edges())
      throw Invalid_input("got " + std::to_string(scales.size()) + " edge length scales for " +
                          std::to_string(connectivity().number_of_edges()) + " edges");
    for(std::size_t e = 0; e < scales.size(); ++e)
      if(!(scales[e] >= 1e-6 && scales[e] <= 1e6))
        throw Invalid_input("the length scale of edge " + std::to_string(e) + " is " + internal::exact_number(scales[e]) +
                            ", outside the supported range [1e-6, 1e6]");
  }

  static void check_same_combinatorics(const std::vector<std::array<int, 3> >& a,
                                       const std::vector<std::array<int, 3> >& b, Eigen::Index nva,
                                       Eigen::Index nvb, const std::string& name)
  {
    if(nva != nvb)
      throw Invalid_input(name + " has " + std::to_string(nvb) + " vertices, pose 1 has " + std::to_string(nva));
    if(a.size() != b.size())
      throw Invalid_input(name + " has " + std::to_string(b.size()) + " faces, pose 1 has " +
                          std::to_string(a.size()));
    auto canonical = [](std::array<int, 3> f) {
      std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
      return f;
    };
    for(std::size_t f = 0; f < a.size(); ++f)
      if(canonical(a[f]) != canonical(b[f]))
        throw Invalid_input(name + ": face " + std::to_string(f) + " differs from pose 1's (different combinatorics)");
  }

  Pipeline m_pipeline;
};

/// \ingroup PkgShapeInterpolationRef
/// `Multiscale_interpolation` with `ConcurrencyTag` = `CGAL::Parallel_tag`: the leaves, the
/// nodes of each level, the per-node preprocessing and the frames of `interpolate_frames()`
/// run in parallel (TBB; link `CGAL::TBB_support`), with the same results.
template <class TriangleMesh, class Registration = CGAL::Default, class Blending = CGAL::Default,
          class SolverTraits = CGAL::Default, class VertexPointMap = CGAL::Default, class Refinement = CGAL::Default>
using Parallel_multiscale_interpolation =
  Multiscale_interpolation<TriangleMesh, Registration, Blending, SolverTraits, VertexPointMap, Refinement,
                           CGAL::Parallel_tag>;

/// \ingroup PkgShapeInterpolationRef
/// One-shot interpolation: preprocesses `poses` with `np` (see `Multiscale_interpolation`)
/// and writes the frame of `weights` into `out`. If `out` is empty it first becomes a copy
/// of the first pose; otherwise it must have the poses' vertices. The `vertex_point_map`
/// of `np` is read for the poses; `out` is written through its internal point map.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
void interpolate(const std::vector<TriangleMesh>& poses, const std::vector<double>& weights, TriangleMesh& out,
                 const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Pose_point_map;
  const Multiscale_interpolation<TriangleMesh, CGAL::Default, CGAL::Default, CGAL::Default, Pose_point_map>
    interpolation(poses, np);
  if(num_vertices(out) == 0)
    out = poses.front();
  interpolation.interpolate(weights, out);
}

/// \cond INTERNAL
// The pipeline of the default policies, sequential: compiled once in the library
// Shape_interpolation::Compiled (src/Shape_interpolation.cpp) for its users.
#define SHAPE_INTERPOLATION_DEFAULT_PIPELINE                                                                      \
  internal::Multiscale_pipeline<Williams_bennamoun_registration, Length_preserving_blending<Default_solver_traits>, \
                                Selectable_refinement, CGAL::Sequential_tag>
#if defined(SHAPE_INTERPOLATION_COMPILED_LIBRARY)
extern template class SHAPE_INTERPOLATION_DEFAULT_PIPELINE;
#endif
/// \endcond

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_MULTISCALE_INTERPOLATION_H

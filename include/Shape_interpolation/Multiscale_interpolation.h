// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_MULTISCALE_INTERPOLATION_H
#define SHAPE_INTERPOLATION_MULTISCALE_INTERPOLATION_H

/// \file Multiscale_interpolation.h
/// The multi-scale interpolation pipeline (Winkler, Drieseberg, Alexa and Hormann 2010)
/// and its one-shot function.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Hierarchy/Patch_hierarchy.h>
#include <Shape_interpolation/Interpolation_policies.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Intrinsic/Pose_weights.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Mesh/internal/Face_graph_check.h>
#include <Shape_interpolation/Mesh/internal/Face_graph_io.h>
#include <Shape_interpolation/Mesh/internal/Thin_poses.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Pipeline/internal/Multiscale_pipeline.h>
#include <Shape_interpolation/Pipeline/internal/Policy_from_parameters.h>
#include <Shape_interpolation/Shape_space/Interpolation_path.h>
#include <Shape_interpolation/Timings.h>
#include <Shape_interpolation/internal/Parallel_for.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// Writes the frame `x` (one row per vertex, in the order of `vertices(out)`) into `out`,
/// through the `vertex_point_map` of `np` (default: `out`'s internal one); `out`'s faces are
/// not touched.
/// \throws Invalid_input if `out` has another number of vertices than `x` has rows.
template <class OutputMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
void write_frame(const Point_matrix& x, OutputMesh& out, const NamedParameters& np = CGAL::parameters::default_values())
{
  internal::write_points(out, CGAL::parameters::choose_parameter(
                                CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                get(CGAL::vertex_point, out)),
                         x);
}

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
/// The class works on positions and faces (`Point_matrix` poses and triangles of vertex
/// indices), so one type serves every mesh type; its constructors from meshes are thin
/// adapters that read any halfedge structure into them, and `interpolate(weights, mesh)`
/// writes a frame back. A mesh is a model of `FaceListGraph` and `HalfedgeListGraph` whose
/// faces are triangles (checked), e.g. `CGAL::Surface_mesh`, `CGAL::Polyhedron_3` or
/// OpenMesh's `TriMesh_ArrayKernelT` through CGAL's adapter. Of these concepts the library
/// uses only `vertices(g)`, `num_vertices(g)`, `faces(g)` (ranges with `first`/`second`, as
/// `CGAL::Iterator_range`), `halfedge(f, g)`, `next(h, g)`, `target(h, g)`, the vertex index
/// map of `CGAL::get_initialized_vertex_index_map()`, and, unless point maps are given, the
/// internal `CGAL::vertex_point` map; the test suite `genericity` runs on a structure that
/// has nothing else. Writing a frame into a mesh also needs a writable point map.
///
/// \tparam Policies an `Interpolation_policies`: the registration, blending and refinement
///         policies (`Default_policies`: Williams-Bennamoun registration, length-preserving
///         blending, `Selectable_refinement`).
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`. In parallel (TBB; link `CGAL::TBB_support`),
///         the leaves, the nodes of each level and the per-node preprocessing run
///         concurrently, and `interpolate_frames()` runs its frames concurrently. The results
///         are the same. `Parallel_multiscale_interpolation<>` is the parallel default.
///
/// Each policy object is the one passed as a named parameter (`registration_policy`,
/// `blending_policy`, `refinement_policy`), else the default-constructed one.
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
template <class Policies = Default_policies, class ConcurrencyTag = CGAL::Sequential_tag>
class Multiscale_interpolation
{
  static_assert(internal::is_interpolation_policies<Policies>::value,
                "Multiscale_interpolation<Policies, ConcurrencyTag>: Policies must be an Interpolation_policies "
                "(the class is not typed on the mesh: Multiscale_interpolation<> has the default policies, and "
                "its constructors take the poses of any mesh type)");

public:
  /// \name Types
  /** @{ */
  /// The policy bundle.
  typedef Policies Interpolation_policies_type;
  /// The registration policy.
  typedef typename Policies::Registration_policy Registration_policy;
  /// The blending policy.
  typedef typename Policies::Blending_policy Blending_policy;
  /// The refinement policy.
  typedef typename Policies::Refinement_policy Refinement_policy;
  /// The concurrency tag (`CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  /// `CGAL::Parallel_if_available_tag`).
  typedef ConcurrencyTag Concurrency_tag;
  /// @}

  /// Preprocesses the poses `poses` (k >= 2 matrices of the same number of rows, one row of
  /// x, y, z per vertex) of the triangles `faces` (vertex indices, consistently oriented,
  /// the same in every pose). The core of the class: the constructors from meshes read the
  /// meshes into these. Named parameters as for the constructor from meshes, except
  /// `vertex_point_map`, which is not used.
  /// \throws Invalid_input as the constructor from meshes, or for a face index outside the
  ///         vertices.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  Multiscale_interpolation(std::vector<Point_matrix> poses, std::vector<std::array<int, 3> > faces,
                           const NamedParameters& np = CGAL::parameters::default_values())
    : m_pipeline((check_pose_matrices(poses, faces), assemble(std::move(poses), std::move(faces), np)))
  {
  }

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
  ///     \cgalParamType{a readable property map from the poses' vertex descriptors to points of any CGAL kernel}
  ///     \cgalParamDefault{`get(CGAL::vertex_point, pose)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{patches_per_node}
  ///     \cgalParamDescription{seed patches per split (m of the paper); patches of fewer faces are leaves}
  ///     \cgalParamType{`int` (at least 2), or `std::optional<int>` (empty: the default)}
  ///     \cgalParamDefault{`Patch_hierarchy_settings::defaults_for()`: 6 (the paper's), or 24 on
  ///                       refined meshes of 20,000 faces or more}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{leaf_faces}
  ///     \cgalParamDescription{patches of fewer faces than this (or than `patches_per_node`) are
  ///                           leaves; larger leaves mean fewer nodes and faster frames, and the
  ///                           refinement mostly recovers the quality (`doc/benchmarks.md` has
  ///                           eight settings on three meshes; `patches_per_node(24)` with
  ///                           `leaf_faces(384)` is its fast setting)}
  ///     \cgalParamType{`int` (at least 0), or `std::optional<int>` (empty: the default)}
  ///     \cgalParamDefault{`Patch_hierarchy_settings::defaults_for()`: 0 (leaves of fewer than
  ///                       `patches_per_node` faces, as in the paper), or 192 on refined meshes of 20,000
  ///                       faces or more}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{random_seed}
  ///     \cgalParamDescription{seed of the random seed faces; equal seeds give bit-identical results}
  ///     \cgalParamType{`unsigned int`}
  ///     \cgalParamDefault{0}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{registration_policy}
  ///     \cgalParamDescription{the registration policy, configured (e.g.
  ///                           `Williams_bennamoun_registration(8)` for 8 sweeps)}
  ///     \cgalParamType{`Registration_policy`}
  ///     \cgalParamDefault{`Registration_policy()`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{blending_policy}
  ///     \cgalParamDescription{the blending policy, configured}
  ///     \cgalParamType{`Blending_policy`}
  ///     \cgalParamDefault{`Blending_policy()`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{refinement_policy}
  ///     \cgalParamDescription{the refinement policy, configured (e.g.
  ///                           `Selectable_refinement(Refinement_method::Wedge, 5)`)}
  ///     \cgalParamType{`Refinement_policy`}
  ///     \cgalParamDefault{`Refinement_policy()`}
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
  template <class PoseRange, class NamedParameters = CGAL::parameters::Default_named_parameters,
            class = std::enable_if_t<!std::is_same<PoseRange, std::vector<Point_matrix> >::value> >
  explicit Multiscale_interpolation(const PoseRange& poses,
                                    const NamedParameters& np = CGAL::parameters::default_values())
    : m_pipeline(from_face_graphs(poses, np))
  {
  }

  /// Preprocesses the poses given as several vertex point maps of one mesh (a user whose
  /// poses are position properties of one mesh): pose p is `mesh` with the points of
  /// `pose_maps[p]`. Named parameters as for the other constructor, except
  /// `vertex_point_map`, which is not used.
  /// \throws Invalid_input for fewer than two maps, and as the other constructor.
  template <class TriangleMesh, class VertexPointMap,
            class NamedParameters = CGAL::parameters::Default_named_parameters>
  Multiscale_interpolation(const TriangleMesh& mesh, const std::vector<VertexPointMap>& pose_maps,
                           const NamedParameters& np = CGAL::parameters::default_values())
    : m_pipeline(from_pose_maps(mesh, pose_maps, np))
  {
  }

  /// The constructor above for maps listed in braces: `Multiscale_interpolation<>(mesh, {map1, map2})`.
  template <class TriangleMesh, class VertexPointMap,
            class NamedParameters = CGAL::parameters::Default_named_parameters>
  Multiscale_interpolation(const TriangleMesh& mesh, std::initializer_list<VertexPointMap> pose_maps,
                           const NamedParameters& np = CGAL::parameters::default_values())
    : m_pipeline(from_pose_maps(mesh, std::vector<VertexPointMap>(pose_maps), np))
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
    return frame_of(checked(weights), timings, Units::poses);
  }

  /// The hierarchy's frame of `weights` before the refinement policy (and the choice of its
  /// start) runs: what `interpolate()` returns with `Refinement_method::None`. For
  /// ablations, and as a start of one's own refinement.
  /// \throws Invalid_input as `interpolate()`.
  Point_matrix unrefined_frame(const std::vector<double>& weights) const
  {
    return unrefined(checked(weights), Units::poses);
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
    return frame_with_start(checked(weights), start, Units::poses);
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
    const Checked_weights w = checked(weights);
    check_edge_length_scales(edge_length_scales);
    Point_matrix out;
    m_pipeline.interpolate(w.values(), edge_length_scales, out, timings);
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
    write_frame(x, out, np);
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
    std::vector<Checked_weights> checked_weights;
    for(const std::vector<double>& w : weights)
      checked_weights.push_back(checked(w));
    const bool independent = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::independent_frames), false);
    std::vector<Point_matrix> frames(weights.size());
    if(independent || weights.size() < 2)
    {
      internal::for_each_index<ConcurrencyTag>(weights.size(), [&](std::size_t i) {
        frames[i] = frame_of(checked_weights[i], nullptr, Units::poses);
      });
      return frames;
    }
    typedef Interpolation_path<Multiscale_interpolation> Path;
    const std::size_t steps = weights.size() - 1;
    const std::size_t per_step = (Path::default_samples - 2) / steps + 1; // at least default_samples in all
    const std::size_t most_samples = Path_settings::most_samples(number_of_vertices());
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
    return m_pipeline.linear_blend(checked(weights).values());
  }

  /// The blended intrinsic targets (edge lengths, dihedral angles) of `weights`.
  Intrinsic_targets targets(const std::vector<double>& weights) const
  {
    return m_pipeline.targets(checked(weights).values(), {});
  }

  /// The targets of the constrained frame of `interpolate_scaled()`: the blended lengths
  /// multiplied by `edge_length_scales`. \throws Invalid_input as `interpolate_scaled()`.
  Intrinsic_targets targets(const std::vector<double>& weights, const std::vector<double>& edge_length_scales) const
  {
    const Checked_weights w = checked(weights);
    check_edge_length_scales(edge_length_scales);
    return m_pipeline.targets(w.values(), edge_length_scales);
  }

  /// The indexed connectivity the pipeline runs on.
  const Triangle_connectivity& connectivity() const { return m_pipeline.connectivity(); }
  /// The poses' positions, one matrix per pose.
  const std::vector<Point_matrix>& pose_points() const { return m_pipeline.poses(); }

  /// \name Normalised units
  /// What paths, cursors and one's own continuation of frames build on: the targets and
  /// frames above in the units of `refinement_state()`, the poses multiplied by
  /// 2^-`normalisation_exponent()` (an exact scaling), for weights checked once.
  /// \throws Invalid_input if the weights are not those of `number_of_poses()` poses.
  /** @{ */
  /// The targets of `weights`, normalised.
  Intrinsic_targets normalised_targets(const Checked_weights& weights) const
  {
    return m_pipeline.targets(of_these_poses(weights).values(), {}, Units::normalised);
  }
  /// `interpolate()`, normalised.
  Point_matrix normalised_frame(const Checked_weights& weights) const
  {
    return frame_of(of_these_poses(weights), nullptr, Units::normalised);
  }
  /// `unrefined_frame()`, normalised.
  Point_matrix normalised_unrefined_frame(const Checked_weights& weights) const
  {
    return unrefined(of_these_poses(weights), Units::normalised);
  }
  /// `interpolate_with_start()`, normalised (`start` too).
  Point_matrix normalised_frame_with_start(const Checked_weights& weights, Point_matrix& start) const
  {
    return frame_with_start(of_these_poses(weights), start, Units::normalised);
  }
  /// `linear_blend()`, normalised.
  Point_matrix normalised_linear_blend(const Checked_weights& weights) const
  {
    return m_pipeline.normalised(m_pipeline.linear_blend(of_these_poses(weights).values()));
  }
  /// Positions `x` in normalised units, in the poses' units.
  Point_matrix in_pose_units(Point_matrix x) const { return m_pipeline.in_pose_units(std::move(x)); }
  /// Positions `x` in the poses' units, in normalised units.
  Point_matrix in_normalised_units(Point_matrix x) const { return m_pipeline.normalised(std::move(x)); }
  /** @} */

private:
  typedef internal::Multiscale_pipeline<Registration_policy, Blending_policy, Refinement_policy, ConcurrencyTag>
    Pipeline;

  typedef typename Pipeline::Units Units;

  Checked_weights checked(const std::vector<double>& weights) const
  {
    return Checked_weights(weights, number_of_poses());
  }

  const Checked_weights& of_these_poses(const Checked_weights& weights) const
  {
    if(weights.values().size() != number_of_poses())
      throw Invalid_input("got " + std::to_string(weights.values().size()) + " weights for " +
                          std::to_string(number_of_poses()) + " poses");
    return weights;
  }

  // The pose whose weights `weights` are (1 for it, 0 for the others), if they are.
  static std::optional<std::size_t> pose_of(const std::vector<double>& weights)
  {
    if(std::count(weights.begin(), weights.end(), 1.) != 1 ||
       std::count(weights.begin(), weights.end(), 0.) + 1 != std::ptrdiff_t(weights.size()))
      return std::nullopt;
    return static_cast<std::size_t>(std::find(weights.begin(), weights.end(), 1.) - weights.begin());
  }

  // The frame of `weights`: for the weights of a pose that pose, else the pipeline's.
  Point_matrix frame_of(const Checked_weights& weights, Frame_timings* timings, Units units) const
  {
    if(const std::optional<std::size_t> pose = pose_of(weights.values()))
    {
      if(timings != nullptr)
        *timings = Frame_timings();
      const Point_matrix& x = m_pipeline.poses()[*pose];
      return units == Units::poses ? x : m_pipeline.normalised(x);
    }
    Point_matrix out;
    m_pipeline.interpolate(weights.values(), {}, out, timings, true, nullptr, units);
    return out;
  }

  Point_matrix unrefined(const Checked_weights& weights, Units units) const
  {
    Point_matrix out;
    m_pipeline.interpolate(weights.values(), {}, out, nullptr, false, nullptr, units);
    return out;
  }

  Point_matrix frame_with_start(const Checked_weights& weights, Point_matrix& start, Units units) const
  {
    if(pose_of(weights.values()))
      return start = frame_of(weights, nullptr, units);
    Point_matrix out;
    m_pipeline.interpolate(weights.values(), {}, out, nullptr, true, &start, units);
    return out;
  }

  template <class PoseRange, class NamedParameters>
  static Pipeline from_face_graphs(const PoseRange& poses, const NamedParameters& np)
  {
    std::vector<Point_matrix> points;
    std::vector<std::array<int, 3> > faces;
    internal::read_face_graph_poses(poses, np, points, faces);
    return assemble(std::move(points), std::move(faces), np);
  }

  template <class TriangleMesh, class VertexPointMap, class NamedParameters>
  static Pipeline from_pose_maps(const TriangleMesh& mesh, const std::vector<VertexPointMap>& pose_maps,
                                 const NamedParameters& np)
  {
    std::vector<Point_matrix> points;
    std::vector<std::array<int, 3> > faces;
    internal::read_pose_maps(mesh, pose_maps, points, faces);
    return assemble(std::move(points), std::move(faces), np);
  }

  // The checks that reading a mesh makes, for poses given as matrices.
  static void check_pose_matrices(const std::vector<Point_matrix>& poses, const std::vector<std::array<int, 3> >& faces)
  {
    if(poses.size() < 2)
      throw Invalid_input("at least two poses are needed, got " + std::to_string(poses.size()));
    for(std::size_t p = 0; p < poses.size(); ++p)
    {
      const std::string name = "pose " + std::to_string(p + 1);
      if(poses[p].rows() == 0 || faces.empty())
        throw Invalid_input(name + " is empty");
      if(poses[p].rows() != poses[0].rows())
        throw Invalid_input(name + " has " + std::to_string(poses[p].rows()) + " vertices, pose 1 has " +
                            std::to_string(poses[0].rows()));
      for(Eigen::Index i = 0; i < poses[p].rows(); ++i)
        if(!poses[p].row(i).allFinite())
          throw Invalid_input(name + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
    }
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(int v : faces[f])
        if(v < 0 || v >= poses[0].rows())
          throw Invalid_input("face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + " of " +
                              std::to_string(poses[0].rows()));
  }

  // The pipeline of poses read into `points` (one matrix per pose) with faces `faces`.
  template <class NamedParameters>
  static Pipeline assemble(std::vector<Point_matrix> points, std::vector<std::array<int, 3> > faces,
                           const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Refinement_policy refinement =
      internal::make_policy<Refinement_policy>(np, internal_np::refinement_policy);
    const Patch_hierarchy_settings hierarchy_settings =
      Patch_hierarchy_settings::defaults_for(faces.size(), refinement.is_enabled())
        .with(internal::optional_parameter<int>(np, internal_np::patches_per_node),
              internal::optional_parameter<int>(np, internal_np::leaf_faces));
    internal::require_at_least("patches_per_node", hierarchy_settings.patches_per_node, 2);
    internal::require_at_least("leaf_faces", hierarchy_settings.leaf_faces, 0);
    const unsigned int seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
    check_magnitude(points);
    internal::check_not_too_thin(points, faces);
    Registration_policy registration =
      internal::make_policy<Registration_policy>(np, internal_np::registration_policy);
    Blending_policy blending = internal::make_policy<Blending_policy>(np, internal_np::blending_policy);
    Triangle_connectivity connectivity(static_cast<std::size_t>(points[0].rows()), std::move(faces));
    Stopwatch clock;
    Patch_hierarchy hierarchy(connectivity, hierarchy_settings.patches_per_node, seed, hierarchy_settings.leaf_faces);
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

  Pipeline m_pipeline;
};

/// \ingroup PkgShapeInterpolationRef
/// `Multiscale_interpolation` with `ConcurrencyTag` = `CGAL::Parallel_tag`: the leaves, the
/// nodes of each level, the per-node preprocessing and the frames of `interpolate_frames()`
/// run in parallel (TBB; link `CGAL::TBB_support`), with the same results.
template <class Policies = Default_policies>
using Parallel_multiscale_interpolation = Multiscale_interpolation<Policies, CGAL::Parallel_tag>;

/// \ingroup PkgShapeInterpolationRef
/// One-shot interpolation: preprocesses `poses` with `np` (see `Multiscale_interpolation`)
/// and writes the frame of `weights` into `out`. If `out` is empty it first becomes a copy
/// of the first pose; otherwise it must have the poses' vertices. The `vertex_point_map`
/// of `np` is read for the poses; `out` is written through its internal point map.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
void interpolate(const std::vector<TriangleMesh>& poses, const std::vector<double>& weights, TriangleMesh& out,
                 const NamedParameters& np = CGAL::parameters::default_values())
{
  const Multiscale_interpolation<> interpolation(poses, np);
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

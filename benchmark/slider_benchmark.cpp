// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// slider_benchmark: an Interpolation_cursor dragged along a closed trajectory through the
// weight simplex of k >= 2 poses, against independent frames and the deformation-gradient
// peer, measured in the same run.
//
//   slider_benchmark [--moves N] [--outside D] [--stops S] [--cursor-threads T] [--subdivide L]
//                    [--patches M] [--leaf-faces F] [NAME=A.obj,B.obj[,C.obj ...] ...]
//
// The trajectory: N (default 200) moves at constant speed around the closed curve
// w_p(a) = 1/k + r cos(a - 2 pi p / k) (k >= 3; for k = 2 the segment back and forth,
// w = (1 - t, t) with t from -D to 1 + D and back), r = 1/k + D, so that the smallest weight
// reaches -D (default D = 0: the curve touches the simplex's border; D = 0.25 leaves it by
// 0.25). For every set (default: a generated tube straight, wound into one and into three
// turns of a helix), one JSON object per line:
//   set, poses, vertices, moves, outside   the set, k, and the trajectory
//   move_ms, move_ms_p95                   median and 95th percentile of one move_to()
//   e_mean_moves                           E averaged over the moved frames
//   rms_step_ratio, max_step_ratio         coherence of the moved frames (closed: the last
//                                          move returns to the start)
//   settle_ms, e_mean_settled              median time of settle() at S (default 10) stops
//                                          evenly spaced along the trajectory (a second
//                                          cursor, moved alike, rests at each) and E
//                                          averaged over the settled frames
//   independent_frame_ms, e_mean_independent
//                                          median time and mean E of independent default
//                                          frames (interpolate()) at the stops' weights
//   e_mean_moves_at_stops                  E of the first cursor's moved frames at the stops
//   jump_ms, e_jump_over_independent       median time of move_to() from a stop to the
//                                          point half the trajectory away (a third cursor),
//                                          and the mean over the stops of the jumped frame's
//                                          E over the independent frame's there
//   dg_frame_ms                            median frame time of the deformation-gradient peer
//   dg_rms_step_ratio, dg_max_step_ratio   the step ratios of the peer's frames along the same
//                                          trajectory (a frame per weight vector, no branch to
//                                          follow: how evenly the shapes themselves change)
//   threaded_move_ms, threaded_move_ratio, threaded_same_frames
//                                          with --cursor-threads T (T >= 2): T cursors on the
//                                          interpolation dragged along the trajectory at once,
//                                          one per thread: the median of all their moves, over
//                                          move_ms, and whether their frames equal the first
//                                          cursor's
// --subdivide L Loop-subdivides every set L times first (default 0); --patches and
// --leaf-faces set the hierarchy as in fidelity_benchmark (default: the library's).

#include "Benchmark_inputs.h"
#include "Command_line.h"
#include "Deformation_gradient_peer.h"

#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Shape_space/Interpolation_cursor.h>
#include <Shape_interpolation/Timings.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace SI = Shape_interpolation;
typedef benchmark::Mesh Mesh;
typedef SI::Multiscale_interpolation<> Interpolation;
typedef SI::Interpolation_cursor<Interpolation> Cursor;

namespace {

// The weights after `move` of `moves` moves along the closed trajectory of k poses.
std::vector<double> trajectory_weights(std::size_t k, int move, int moves, double outside)
{
  const double a = 2 * M_PI * move / moves;
  if(k == 2)
  {
    const double t = -outside + (1 + 2 * outside) * 0.5 * (1 - std::cos(a));
    return {1 - t, t};
  }
  std::vector<double> w(k);
  const double r = 1. / static_cast<double>(k) + outside;
  for(std::size_t p = 0; p < k; ++p)
    w[p] = 1. / static_cast<double>(k) + r * std::cos(a - 2 * M_PI * static_cast<double>(p) / static_cast<double>(k));
  return w;
}

double percentile(std::vector<double> values, double q)
{
  std::sort(values.begin(), values.end());
  return values.empty() ? 0. : values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5)];
}

double energy(const Interpolation& interpolation, const std::vector<double>& w, const SI::Point_matrix& x)
{
  return SI::intrinsic_energy(interpolation.connectivity(), interpolation.targets(w), x);
}

double mean(const std::vector<double>& v)
{
  double sum = 0;
  for(double x : v)
    sum += x / static_cast<double>(v.size());
  return sum;
}

struct Stops
{
  std::vector<double> settle_ms, settled_energy, independent_ms, independent_energy, moved_energy;
  std::vector<double> jump_ms, jump_energy;
};

// The second cursor: moved along the trajectory, resting at every stop; the independent
// frames and the jumps at the stops.
Stops measure_stops(const Interpolation& interpolation, int moves, double outside, int stops,
                    const std::vector<double>& moved_energy)
{
  const std::size_t k = interpolation.number_of_poses();
  Stops out;
  SI::Stopwatch clock;
  Cursor resting(interpolation);
  resting.move_to(trajectory_weights(k, 0, moves, outside));
  for(int m = 1; m <= moves; ++m)
  {
    const std::vector<double> w = trajectory_weights(k, m, moves, outside);
    resting.move_to(w);
    if(m % (moves / stops) != 0)
      continue;
    clock.lap();
    const SI::Point_matrix settled = resting.settle();
    out.settle_ms.push_back(clock.lap());
    out.settled_energy.push_back(energy(interpolation, w, settled));
    const SI::Point_matrix independent = interpolation.interpolate(w);
    out.independent_ms.push_back(clock.lap());
    out.independent_energy.push_back(energy(interpolation, w, independent));
    out.moved_energy.push_back(moved_energy[static_cast<std::size_t>(m - 1)]);
    Cursor jumping(interpolation);
    jumping.move_to(w);
    clock.lap();
    const std::vector<double> far = trajectory_weights(k, m + moves / 2, moves, outside);
    const SI::Point_matrix jumped = jumping.move_to(far);
    out.jump_ms.push_back(clock.lap());
    out.jump_energy.push_back(energy(interpolation, far, jumped) /
                              energy(interpolation, far, interpolation.interpolate(far)));
  }
  return out;
}

// The frames of a cursor dragged along the trajectory (the first move, a jump, included) and
// the times of its moves after the first.
struct Drag
{
  std::vector<SI::Point_matrix> frames;
  std::vector<double> move_ms;
};

Drag dragged(const Interpolation& interpolation, int moves, double outside)
{
  const std::size_t k = interpolation.number_of_poses();
  Cursor cursor(interpolation);
  Drag drag;
  drag.frames.push_back(cursor.move_to(trajectory_weights(k, 0, moves, outside)));
  SI::Stopwatch clock;
  for(int m = 1; m <= moves; ++m)
  {
    const std::vector<double> w = trajectory_weights(k, m, moves, outside);
    clock.lap();
    drag.frames.push_back(cursor.move_to(w));
    drag.move_ms.push_back(clock.lap());
  }
  return drag;
}

// Prints the threaded keys: `threads` cursors dragged at once, one per thread.
void print_threaded(const Interpolation& interpolation, int moves, double outside, int threads, const Drag& single)
{
  std::vector<Drag> drags(static_cast<std::size_t>(threads));
  std::vector<std::thread> workers;
  for(std::size_t t = 0; t < drags.size(); ++t)
    workers.emplace_back([&, t] { drags[t] = dragged(interpolation, moves, outside); });
  for(std::thread& w : workers)
    w.join();
  std::vector<double> move_ms;
  bool same = true;
  for(const Drag& d : drags)
  {
    move_ms.insert(move_ms.end(), d.move_ms.begin(), d.move_ms.end());
    same = same && d.frames == single.frames;
  }
  std::printf(", \"threaded_move_ms\": %.3f, \"threaded_move_ratio\": %.3f, \"threaded_same_frames\": %s",
              benchmark::median(move_ms), benchmark::median(move_ms) / benchmark::median(single.move_ms),
              same ? "true" : "false");
}

void run(const benchmark::Named_pair& set, const benchmark::Hierarchy_settings& hierarchy, int moves, double outside,
         int stops, int cursor_threads)
{
  const Interpolation interpolation(set.poses, hierarchy.parameters(SI::Selectable_refinement()));
  const std::size_t k = interpolation.number_of_poses();
  const Drag drag = dragged(interpolation, moves, outside);
  const std::vector<SI::Point_matrix>& frames = drag.frames;
  const std::vector<double>& move_ms = drag.move_ms;
  std::vector<double> moved_energy;
  for(int m = 1; m <= moves; ++m)
    moved_energy.push_back(energy(interpolation, trajectory_weights(k, m, moves, outside), frames[m]));
  const SI::Step_ratios coherence = SI::step_ratios(frames);
  const Stops at = measure_stops(interpolation, moves, outside, stops, moved_energy);

  const benchmark::Deformation_gradient_peer peer(interpolation.connectivity(), interpolation.pose_points());
  std::vector<double> dg_ms;
  std::vector<SI::Point_matrix> dg_frames;
  SI::Stopwatch clock;
  for(int m = 0; m <= moves; ++m)
  {
    clock.lap();
    dg_frames.push_back(peer.interpolate(trajectory_weights(k, m, moves, outside)));
    dg_ms.push_back(clock.lap());
  }
  const SI::Step_ratios dg_coherence = SI::step_ratios(dg_frames);
  std::printf("{\"set\": \"%s\", \"poses\": %zu, \"vertices\": %zu, \"moves\": %d, \"outside\": %g, "
              "\"move_ms\": %.3f, \"move_ms_p95\": %.3f, \"settle_ms\": %.1f, \"jump_ms\": %.1f, "
              "\"independent_frame_ms\": %.1f, \"dg_frame_ms\": %.3f, \"e_mean_moves\": %.4e, "
              "\"e_mean_moves_at_stops\": %.4e, \"e_mean_settled\": %.4e, \"e_mean_independent\": %.4e, "
              "\"e_jump_over_independent\": %.3f, "
              "\"rms_step_ratio\": %.4f, \"max_step_ratio\": %.4f, \"dg_rms_step_ratio\": %.4f, "
              "\"dg_max_step_ratio\": %.4f",
              set.name.c_str(), k, interpolation.number_of_vertices(), moves, outside, benchmark::median(move_ms),
              percentile(move_ms, 0.95), benchmark::median(at.settle_ms), benchmark::median(at.jump_ms),
              benchmark::median(at.independent_ms), benchmark::median(dg_ms), mean(moved_energy),
              mean(at.moved_energy), mean(at.settled_energy), mean(at.independent_energy), mean(at.jump_energy),
              coherence.rms, coherence.largest, dg_coherence.rms, dg_coherence.largest);
  if(cursor_threads >= 2)
    print_threaded(interpolation, moves, outside, cursor_threads, drag);
  std::printf("}\n");
  std::fflush(stdout);
}

benchmark::Named_pair tube_set()
{
  benchmark::Named_pair set{"tube-helix-1-3", std::vector<Mesh>(3)};
  for(int p = 0; p < 3; ++p)
  {
    SI::Tube_parameters tube;
    tube.helix_turns = p == 0 ? 0. : p == 1 ? 1. : 3.;
    SI::make_tube(set.poses[static_cast<std::size_t>(p)], tube);
  }
  return set;
}

} // namespace

int main(int argc, char** argv)
{
  return command_line::guarded_main("slider_benchmark", [&]() -> int {
    int moves = 200, stops = 10, subdivisions = 0, cursor_threads = 0;
    double outside = 0;
    benchmark::Hierarchy_settings hierarchy;
    std::vector<benchmark::Named_pair> sets;
    for(int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      if(hierarchy.parse(argc, argv, i))
        continue;
      if(a == "--moves" && i + 1 < argc)
        moves = std::stoi(argv[++i]);
      else if(a == "--outside" && i + 1 < argc)
        outside = std::stod(argv[++i]);
      else if(a == "--stops" && i + 1 < argc)
        stops = std::stoi(argv[++i]);
      else if(a == "--subdivide" && i + 1 < argc)
        subdivisions = std::stoi(argv[++i]);
      else if(a == "--cursor-threads" && i + 1 < argc)
        cursor_threads = std::stoi(argv[++i]);
      else if(!a.empty() && a[0] == '-')
        throw SI::Invalid_input("unknown option " + a);
      else
        sets.push_back(benchmark::read_set(a));
    }
    if(stops < 1 || moves < 2 * stops)
      throw SI::Invalid_input("--moves needs at least twice --stops, and --stops at least 1");
    if(!(outside >= 0 && outside <= 1))
      throw SI::Invalid_input("--outside needs a distance in [0, 1]");
    if(cursor_threads < 0)
      throw SI::Invalid_input("--cursor-threads needs a count of at least 0");
    if(subdivisions < 0)
      throw SI::Invalid_input("--subdivide needs a count of at least 0");
    if(sets.empty())
      sets.push_back(tube_set());
    for(benchmark::Named_pair& set : sets)
    {
      for(int k = 0; k < subdivisions; ++k)
        set.poses = benchmark::subdivided(set.poses);
      run(set, hierarchy, moves, outside, stops, cursor_threads);
    }
    return 0;
  });
}

// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// shape_interpolate: the command-line front end of Shape_interpolation.
// Reads k >= 2 poses (OBJ, OFF, PLY) with identical combinatorics, writes interpolated
// frames, optionally along a key-frame path (`--keys`) and as one animated glTF binary
// (`--glb`); `--demo DIR` runs the built-in tube -> 3-turn helix example without input files.

#include "Command_line.h"

#include <Shape_interpolation/IO/Read_pose.h>
#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Shape_space/Interpolation_path.h>
#include <Shape_interpolation/Shape_space/Key_frame_path.h>
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
#include <Shape_interpolation/IO/Write_gltf.h>
#endif

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace SI = Shape_interpolation;
namespace fs = std::filesystem;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

namespace {

using command_line::parse_integer;
using command_line::parse_number;
using command_line::Usage_error;

const char* const usage =
  "usage: shape_interpolate [options] POSE1 POSE2 [POSE3 ...]\n"
  "       shape_interpolate --demo DIR\n"
  "  --t T                 two poses: weights (1-T, T); T outside [0,1] extrapolates\n"
  "  --weights w1,...,wk   any number of poses (sum 1)\n"
  "  --frames N            N frames with T = 0, 1/(N-1), ..., 1 (two poses); with --keys\n"
  "                        N frames evenly spaced over the key times (default 30);\n"
  "                        N <= 100000, frames written as they are made\n"
  "  --keys FILE           frames along a key-frame path, one key per line:\n"
  "                        'time w1 ... wk' (k poses; whitespace or commas, # comments)\n"
  "  --key-interpolation M linear or catmull-rom (default) between the keys\n"
  "  --independent-frames  with --frames or --keys: solve every frame on its own (the\n"
  "                        default takes the frames from one coherent path,\n"
  "                        Interpolation_path, which never pops between frames)\n"
  "  -o OUT                output file (.off/.obj/.ply); with --frames or --keys a\n"
  "                        pattern with one %d, or %04d for 4 digits with zeros (a\n"
  "                        width needs the 0: %4d, which pads with spaces, is refused)\n"
  "  --glb FILE.glb        also write the frames as one animated glTF 2.0 binary (morph\n"
  "                        targets, a step animation; frame times from the keys, else\n"
  "                        1/24 s apart; each frame is added as it is made, at most\n"
  "                        4 GB); -o is then optional\n"
  "  --seed S              hierarchy seed (default 0)\n"
  "  --patches M           patches per node (default 6; 24 on refined meshes of 20,000\n"
  "                        faces or more)\n"
  "  --leaf-faces F        patches of fewer than F faces are leaves (default 0: fewer\n"
  "                        than M; 192 on refined meshes of 20,000 faces or more);\n"
  "                        larger leaves give faster frames\n"
  "  --sweeps K            registration sweeps (default 4)\n"
  "  --refinement R        none, wedge, gauss-newton, wedge+gauss-newton (default) or\n"
  "                        wedge+local-gauss-newton\n"
  "  --refinement-iterations K\n"
  "                        refinement iterations (default: the method's own)\n"
  "  --timings             print one JSON object on stdout: stage times (ms) and, per\n"
  "                        frame, the intrinsic energy E and error quantiles\n"
  "  --progress            show the progress on stderr also when it is not a terminal,\n"
  "                        one line per update (a terminal gets one line, rewritten)\n"
  "  --quiet               print nothing on stderr but errors: no progress, and no last\n"
  "                        line naming what was written\n"
  "  --demo DIR            tube -> 3-turn helix demo: frames, an error table and, with\n"
  "                        TinyGLTF, DIR/helix.glb\n"
  "  -h, --help            this text\n"
  "  --version             the version\n";

struct Options
{
  std::vector<std::string> poses;
  std::vector<double> weights;
  bool has_t = false, has_weights = false, timings = false, has_key_interpolation = false;
  bool independent_frames = false, quiet = false, progress = false;
  double t = 0.5;
  int frames = 0, sweeps = 4, refinement_iterations = -1; // -1: the default
  std::optional<int> patches, leaf_faces;                   // none: the default
  SI::Refinement_method refinement = SI::Selectable_refinement::default_method;
  SI::Key_interpolation key_interpolation = SI::Key_interpolation::Catmull_rom;
  unsigned int seed = 0;
  std::string output, demo, keys, glb;
};

// Frames made along --keys without --frames.
const int default_key_frames = 30;
// Seconds between frames in --glb without --keys.
const double glb_frames_per_second = 24;

SI::Refinement_method parse_refinement(const std::string& option, const std::string& text)
{
  try
  {
    return SI::refinement_method_from_name(text);
  }
  catch(const SI::Invalid_input& e)
  {
    throw Usage_error(option + ": " + e.what());
  }
}

SI::Key_interpolation parse_key_interpolation(const std::string& option, const std::string& text)
{
  for(SI::Key_interpolation m : {SI::Key_interpolation::Linear, SI::Key_interpolation::Catmull_rom})
    if(text == SI::key_interpolation_name(m))
      return m;
  throw Usage_error(option + " expects linear or catmull-rom, got '" + text + "'");
}

// The combinations of options that make sense.
void check_options(const Options& o)
{
  if(o.quiet && o.progress)
    throw Usage_error("--quiet and --progress exclude each other");
  if(!o.demo.empty())
  {
    if(!o.poses.empty())
      throw Usage_error("--demo takes no pose files");
    if(o.has_t || o.has_weights || o.frames > 0 || !o.keys.empty() || o.has_key_interpolation ||
       o.independent_frames || !o.output.empty() || !o.glb.empty() || o.timings)
      throw Usage_error("--demo takes only the hierarchy and refinement options (--seed, --patches, --leaf-faces, "
                        "--sweeps, --refinement, --refinement-iterations) and --quiet or --progress");
    return;
  }
  if(o.poses.size() < 2)
    throw Usage_error("at least two pose files are needed");
  const bool has_keys = !o.keys.empty();
  if(o.has_t + o.has_weights + has_keys > 1 || (o.frames > 0 && (o.has_t || o.has_weights)))
    throw Usage_error("--t, --weights, --frames and --keys exclude each other (except --frames with --keys)");
  if((o.has_t || (o.frames > 0 && !has_keys)) && o.poses.size() != 2)
    throw Usage_error("--t and --frames need exactly two poses; use --weights or --keys");
  if(o.has_key_interpolation && !has_keys)
    throw Usage_error("--key-interpolation needs --keys");
  if(o.independent_frames && o.frames == 0 && !has_keys)
    throw Usage_error("--independent-frames needs --frames or --keys");
  if(!o.glb.empty())
  {
#ifndef SHAPE_INTERPOLATION_HAS_TINYGLTF
    throw Usage_error("--glb: this shape_interpolate was built without TinyGLTF (libtinygltf-dev)");
#endif
    if(fs::path(o.glb).extension() != ".glb")
      throw Usage_error(o.glb + ": the --glb output must end in .glb");
  }
  if(o.has_weights && o.weights.size() != o.poses.size())
    throw Usage_error("--weights has " + std::to_string(o.weights.size()) + " values for " +
                      std::to_string(o.poses.size()) + " poses");
  if(o.output.empty() && !o.timings && o.glb.empty())
    throw Usage_error("nothing to do: give -o OUT, --glb FILE.glb or --timings");
}

Options parse(int argc, char** argv)
{
  Options o;
  for(command_line::Arguments args(argc, argv, usage); args.next();)
  {
    const std::string& a = args.current();
    if(a == "--t")
    {
      o.t = parse_number(a, args.value());
      o.has_t = true;
    }
    else if(a == "--weights")
    {
      for(const std::string& item : command_line::split_list(args.value()))
        o.weights.push_back(parse_number(a, item));
      o.has_weights = true;
    }
    else if(a == "--frames")
      o.frames = static_cast<int>(parse_integer(a, args.value(), 2, 100000));
    else if(a == "-o")
      o.output = args.value();
    else if(a == "--seed")
      o.seed = static_cast<unsigned int>(parse_integer(a, args.value(), 0, 4294967295L));
    else if(a == "--patches")
      o.patches = static_cast<int>(parse_integer(a, args.value(), 2, 1000));
    else if(a == "--leaf-faces")
      o.leaf_faces = static_cast<int>(parse_integer(a, args.value(), 0, 1000000000));
    else if(a == "--sweeps")
      o.sweeps = static_cast<int>(parse_integer(a, args.value(), 0, 100000));
    else if(a == "--refinement")
      o.refinement = parse_refinement(a, args.value());
    else if(a == "--refinement-iterations")
      o.refinement_iterations = static_cast<int>(parse_integer(a, args.value(), 0, 1000000));
    else if(a == "--timings")
      o.timings = true;
    else if(a == "--keys")
      o.keys = args.value();
    else if(a == "--key-interpolation")
    {
      o.key_interpolation = parse_key_interpolation(a, args.value());
      o.has_key_interpolation = true;
    }
    else if(a == "--glb")
      o.glb = args.value();
    else if(a == "--independent-frames")
      o.independent_frames = true;
    else if(a == "--quiet")
      o.quiet = true;
    else if(a == "--progress")
      o.progress = true;
    else if(a == "--demo")
      o.demo = args.value();
    else if(args.is_option())
      throw Usage_error("unknown option " + a);
    else
      o.poses.push_back(a);
  }
  check_options(o);
  return o;
}

// The extension of `path` if it is one we write, else an error.
void check_output_extension(const std::string& path)
{
  const std::string ext = fs::path(path).extension().string();
  if(ext != ".off" && ext != ".obj" && ext != ".ply")
    throw Usage_error(path + ": output must end in .off, .obj or .ply");
}

// Output path of frame `index` from a pattern holding exactly one %d (optionally %0Nd, never
// padded with spaces).
std::string frame_path(const std::string& pattern, int index)
{
  char buffer[4096];
  std::snprintf(buffer, sizeof buffer, pattern.c_str(), index);
  return buffer;
}

void check_frame_pattern(const std::string& pattern)
{
  int conversions = 0;
  for(std::size_t i = 0; i < pattern.size(); ++i)
  {
    if(pattern[i] != '%')
      continue;
    if(i + 1 < pattern.size() && pattern[i + 1] == '%')
    {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while(j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j])))
      ++j;
    if(j >= pattern.size() || pattern[j] != 'd' || j - i > 4)
      throw Usage_error(pattern + ": the -o pattern may hold only %d or %0Nd");
    if(j > i + 1 && pattern[i + 1] != '0')
      throw Usage_error(pattern + ": a width in the -o pattern pads with spaces; write %0" +
                        pattern.substr(i + 1, j - i) + " to pad with zeros");
    ++conversions;
    i = j;
  }
  if(conversions != 1 || pattern.size() > 4000)
    throw Usage_error(pattern + ": with --frames or --keys, -o must contain exactly one %d");
}

// What removes the staging folders of a run that SIGINT, SIGTERM or SIGHUP interrupts:
// fixed storage, filled before each folder or file exists, and a handler that calls only
// async-signal-safe functions (unlink, rmdir, signal, raise) and then lets the signal end
// the run as it would have. A signal that arrives during the renames (in any thread) is
// held until they are done, so that the outputs are all renamed or none.
namespace interruption {

constexpr int max_folders = 4, max_extensions = 4, max_path = 4096;
char folders[max_folders][max_path];
volatile std::sig_atomic_t folder_count = 0;
char extensions[max_extensions][32];
volatile std::sig_atomic_t extension_count = 0;
volatile std::sig_atomic_t file_count = 0; // staged files are 0<ext>, 1<ext>, ... (in some folder)
std::atomic<bool> renaming{false};
std::atomic<int> held_signal{0};
constexpr int signals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void remove_staging_folders(int signal)
{
  if(renaming)
  {
    held_signal = signal;
    return;
  }
  char path[max_path + 64];
  for(int f = 0; f < folder_count; ++f)
  {
    int end = 0;
    while(folders[f][end] != 0)
      path[end] = folders[f][end], ++end;
    path[end++] = '/';
    for(int i = 0; i < file_count; ++i)
    {
      char digits[16];
      int n = 0;
      for(int v = i; n == 0 || v > 0; v /= 10)
        digits[n++] = static_cast<char>('0' + v % 10);
      int p = end;
      while(n > 0)
        path[p++] = digits[--n];
      for(int e = 0; e < extension_count; ++e)
      {
        int q = p;
        for(const char* c = extensions[e]; *c != 0; ++c)
          path[q++] = *c;
        path[q] = 0;
        unlink(path);
      }
    }
    rmdir(folders[f]);
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

} // namespace interruption

#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
// An animated .glb written frame by frame to the staged file `staged` of the output
// `target`; its errors name `target`.
class Glb_output
{
public:
  Glb_output(const std::string& staged, const std::string& target, const std::vector<std::array<int, 3> >& faces,
             std::size_t vertices, const std::vector<double>& times)
    : m_staged(staged), m_target(target)
  {
    guarded([&] { m_writer.reset(new SI::Gltf_animation_writer(staged, faces, vertices, times)); });
  }
  void add_frame(const SI::Point_matrix& x)
  {
    guarded([&] { m_writer->add_frame(x); });
  }
  void finish()
  {
    guarded([&] { m_writer->finish(); });
  }

private:
  template <class Step>
  void guarded(Step step)
  {
    try
    {
      step();
    }
    catch(const SI::Invalid_input& e)
    {
      const std::string what = e.what();
      if(what.compare(0, m_staged.size() + 1, m_staged + ":") == 0)
        throw SI::Invalid_input(m_target + what.substr(m_staged.size()));
      throw SI::Invalid_input(m_target + ": " + what);
    }
  }

  std::string m_staged, m_target;
  std::unique_ptr<SI::Gltf_animation_writer> m_writer;
};
#endif

// Writes every output first into a private staging folder beside it (one per output folder,
// ".shape_interpolate-XXXXXX", made by mkdtemp: unique, unpredictable and created
// exclusively, so no planted file or link is ever written through), then, once all are
// written and no target is a directory, renames them onto their targets. Each rename is
// atomic, so a file that a run reports as written is complete, also when several runs write
// it at once (the last rename wins). A failure before the renames leaves no output; the
// staging folders are removed on every exit that runs destructors and on SIGINT, SIGTERM
// and SIGHUP. Only a run killed otherwise (SIGKILL) leaves a staging folder, which is safe
// to delete, but never a partial output.
class Frame_writer
{
public:
  Frame_writer()
  {
    for(int signal : interruption::signals)
    {
      struct sigaction action = {}, previous = {};
      action.sa_handler = interruption::remove_staging_folders;
      sigemptyset(&action.sa_mask);
      sigaction(signal, nullptr, &previous);
      if(previous.sa_handler != SIG_IGN) // a run started to ignore the signal keeps ignoring it
        sigaction(signal, &action, nullptr);
    }
  }
  ~Frame_writer()
  {
    for(const auto& staging : m_staging)
    {
      std::error_code ec;
      fs::remove_all(staging.second, ec);
    }
    interruption::folder_count = 0;
    interruption::file_count = 0;
  }
  // The meshes added from now on are written with the vertices and faces of the pose file
  // read into `faces`: the first `faces.vertex_count` vertices of a mesh, the copies of split
  // vertices left out, and `faces.polygons`.
  void keep_file_faces(const SI::Pose_file_faces& faces) { m_file_faces = &faces; }
  void add(const Mesh& mesh, const std::string& path)
  {
    const std::string tmp = temporary(path);
    if(!std::ofstream(tmp))
      throw SI::Invalid_input(path + ": cannot be written (" + std::strerror(errno) + ")");
    bool written = false;
    if(m_file_faces)
    {
      std::vector<Point> points;
      points.reserve(m_file_faces->vertex_count);
      for(Mesh::Vertex_index v : vertices(mesh))
        if(v.idx() < m_file_faces->vertex_count)
          points.push_back(mesh.point(v));
      written =
        CGAL::IO::write_polygon_soup(tmp, points, m_file_faces->polygons, CGAL::parameters::stream_precision(17));
    }
    else
      written = CGAL::IO::write_polygon_mesh(tmp, mesh, CGAL::parameters::stream_precision(17));
    if(!written)
      throw SI::Invalid_input(path + ": cannot be written");
  }
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
  // An animated .glb of `vertices` vertices with `faces` at `times` (seconds), staged as
  // the other outputs are and written as its frames are added.
  std::unique_ptr<Glb_output> start_glb(const std::string& path, const std::vector<std::array<int, 3> >& faces,
                                        std::size_t vertices, const std::vector<double>& times)
  {
    const std::string staged = temporary(path);
    const std::string extension = fs::path(path).extension().string();
    register_extension(extension + ".partial"); // the files of the Gltf_animation_writer
    register_extension(extension + ".bin.partial");
    return std::unique_ptr<Glb_output>(new Glb_output(staged, path, faces, vertices, times));
  }
#endif
  void commit()
  {
    // Signals are held from the first rename to the end of commit(), also when it throws.
    struct Held_signals
    {
      Held_signals() { interruption::renaming = true; }
      ~Held_signals()
      {
        interruption::renaming = false;
        if(const int signal = interruption::held_signal.exchange(0))
          interruption::remove_staging_folders(signal);
      }
    } held;
    for(const auto& f : m_pending)
    {
      std::error_code ec;
      if(fs::is_directory(fs::symlink_status(f.second, ec)))
        throw SI::Invalid_input(f.second + ": cannot be written (a directory is in the way)");
    }
    for(const auto& f : m_pending)
    {
      std::error_code ec;
      fs::rename(f.first, f.second, ec);
      if(ec)
        throw SI::Invalid_input(f.second + ": cannot be written (" + ec.message() + ")");
    }
    m_pending.clear();
  }

private:
  // The staged file written for `path`, registered for the rename.
  std::string temporary(const std::string& path)
  {
    const fs::path target(path);
    const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::error_code ec;
    if(!fs::is_directory(dir, ec))
      throw SI::Invalid_input(path + ": the output folder does not exist");
    const std::string key = fs::absolute(dir, ec).lexically_normal().string();
    auto staging = m_staging.find(key);
    if(staging == m_staging.end())
    {
      const std::string name = (dir / ".shape_interpolate-XXXXXX").string();
      const int slot = interruption::folder_count;
      if(slot == interruption::max_folders || name.size() >= interruption::max_path)
        throw SI::Invalid_input(path + ": cannot be written (too many output folders, or a path too long)");
      std::memcpy(interruption::folders[slot], name.c_str(), name.size() + 1);
      interruption::folder_count = slot + 1;
      if(mkdtemp(interruption::folders[slot]) == nullptr)
      {
        interruption::folder_count = slot;
        throw SI::Invalid_input(path + ": cannot be written (" + std::strerror(errno) + ")");
      }
      staging = m_staging.emplace(key, std::string(interruption::folders[slot])).first;
    }
    register_extension(target.extension().string());
    const std::string tmp =
      (fs::path(staging->second) / (std::to_string(m_pending.size()) + target.extension().string())).string();
    m_pending.push_back({tmp, path});
    interruption::file_count = static_cast<std::sig_atomic_t>(m_pending.size());
    return tmp;
  }

  // Makes `extension` known to the signal handler (outputs end in .off, .obj, .ply or .glb;
  // the staged .glb comes with the Gltf_animation_writer's .glb.partial and .glb.bin.partial).
  static void register_extension(const std::string& extension)
  {
    for(int e = 0; e < interruption::extension_count; ++e)
      if(extension == interruption::extensions[e])
        return;
    const int slot = interruption::extension_count;
    if(slot == interruption::max_extensions || extension.size() >= sizeof interruption::extensions[slot])
      throw SI::Invalid_input(extension + ": unexpected output extension");
    std::memcpy(interruption::extensions[slot], extension.c_str(), extension.size() + 1);
    interruption::extension_count = slot + 1;
  }

  std::map<std::string, std::string> m_staging;                 // output folder -> its staging folder
  std::vector<std::pair<std::string, std::string> > m_pending; // staged file, target
  const SI::Pose_file_faces* m_file_faces = nullptr;
};

// The progress of a run on the standard error: none, one line that every update rewrites in
// place (on a terminal), or updates on lines of their own (--progress on a file or pipe).
// A phase is one step that cannot be observed ("preprocessing ...", then "preprocessing:
// 1.2 s"), one step whose share done is told ("coherent path of 41 samples: 45 %, 2.1 s
// elapsed, about 2.6 s left"), or a count of steps ("frame 3 of 10, 4.2 s elapsed, about
// 9.8 s left", with an estimate from the mean time of the steps done). Updates are shown at
// most ten times a second in place and once a second on lines, the first and last always,
// so that steps that take no time show no more than two lines.
class Progress
{
public:
  enum Mode
  {
    off,
    in_place,
    lines
  };

  // The mode of the options: --quiet is off, --progress or a terminal shows the progress.
  static Mode mode_of(const Options& o)
  {
    if(o.quiet)
      return off;
    if(isatty(STDERR_FILENO))
      return in_place;
    return o.progress ? lines : off;
  }

  explicit Progress(Mode mode) : m_mode(mode) {}
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // A line left in place (by an error) is ended, so that what follows starts a line.
  ~Progress()
  {
    if(m_width > 0)
      std::cerr << std::endl;
  }

  // A phase of one step, `what`, begins.
  void begin(const std::string& what)
  {
    start(what);
    show(what + " ...", false);
  }

  // The phase begun by begin() ends: its time, kept on its line, or with `keep` false
  // cleared from a terminal (where the standard output reports the phase).
  void end(bool keep = true)
  {
    const std::string line = m_what + ": " + seconds(elapsed());
    if(keep || m_mode != in_place)
      show(line, true);
    else if(m_width > 0)
    {
      std::cerr << '\r' << std::string(m_width, ' ') << '\r' << std::flush;
      m_width = 0;
    }
  }

  // The share `done` (in [0, 1]) of the phase begun by begin() is done (all of it is always
  // shown); end() ends the phase.
  void share(double done)
  {
    if(!due(done >= 1))
      return;
    char percent[16];
    std::snprintf(percent, sizeof percent, "%.0f %%", 100 * done);
    show(m_what + ": " + percent + ", " + seconds(m_shown) + " elapsed" + left(done, 1), false);
  }

  // A phase of counted steps, each a `what` ("frame"), begins.
  void begin_steps(const std::string& what) { start(what); }

  // Step `done` (from 1) of `total` is done.
  void step(std::size_t done, std::size_t total)
  {
    const bool last = done >= total;
    if(!due(last))
      return;
    std::string line = m_what + " " + std::to_string(done) + " of " + std::to_string(total) + ", " +
                       seconds(m_shown) + " elapsed";
    show(line + left(static_cast<double>(done), static_cast<double>(total)), last);
  }

private:
  typedef std::chrono::steady_clock Clock;

  void start(const std::string& what)
  {
    m_what = what;
    m_start = Clock::now();
    m_shown = -1;
  }

  // Whether an update is shown now (see the class description); its time is then m_shown.
  bool due(bool last)
  {
    if(m_mode == off)
      return false;
    const double s = elapsed();
    if(!last && m_shown >= 0 && s - m_shown < (m_mode == in_place ? 0.1 : 1.0))
      return false;
    m_shown = s;
    return true;
  }

  // ", about 2.6 s left" when `done` of `total` took m_shown seconds (nothing before any is
  // done, or when all is).
  std::string left(double done, double total) const
  {
    return done > 0 && done < total ? ", about " + seconds(m_shown / done * (total - done)) + " left" : std::string();
  }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - m_start).count(); }

  // "4.2 s", or "3 min 05 s" from a minute on.
  static std::string seconds(double s)
  {
    char buffer[64];
    if(s < 59.95)
      std::snprintf(buffer, sizeof buffer, "%.1f s", s);
    else
    {
      const long whole = std::lround(s);
      std::snprintf(buffer, sizeof buffer, "%ld min %02ld s", whole / 60, whole % 60);
    }
    return buffer;
  }

  // Shows `line`, on a terminal over the line in place; a `last` line is ended there.
  void show(const std::string& line, bool last)
  {
    if(m_mode == off)
      return;
    if(m_mode == lines)
    {
      std::cerr << line << std::endl;
      return;
    }
    std::string text = "\r" + line;
    if(line.size() < m_width)
      text.append(m_width - line.size(), ' ');
    m_width = last ? 0 : line.size();
    std::cerr << text << (last ? "\n" : "") << std::flush;
  }

  Mode m_mode;
  std::string m_what;
  Clock::time_point m_start = Clock::now();
  double m_shown = -1;     // seconds into the phase of the last update shown, -1 before the first
  std::size_t m_width = 0; // characters of the line in place, 0 if there is none
};

std::string json_stages(const SI::Frame_timings& t)
{
  std::ostringstream s;
  s << "{\"targets_and_leaves\": " << t.targets_and_leaves_ms << ", \"registration\": " << t.registration_ms
    << ", \"blending\": " << t.blending_ms << ", \"refinement\": " << t.refinement_ms
    << ", \"total\": " << t.total_ms << "}";
  return s.str();
}

SI::Frame_timings median_timings(std::vector<SI::Frame_timings> v)
{
  auto median = [&](double SI::Frame_timings::*field) {
    std::vector<double> x;
    for(const SI::Frame_timings& t : v)
      x.push_back(t.*field);
    std::sort(x.begin(), x.end());
    return x.size() % 2 ? x[x.size() / 2] : 0.5 * (x[x.size() / 2 - 1] + x[x.size() / 2]);
  };
  SI::Frame_timings m;
  m.targets_and_leaves_ms = median(&SI::Frame_timings::targets_and_leaves_ms);
  m.registration_ms = median(&SI::Frame_timings::registration_ms);
  m.blending_ms = median(&SI::Frame_timings::blending_ms);
  m.refinement_ms = median(&SI::Frame_timings::refinement_ms);
  m.total_ms = median(&SI::Frame_timings::total_ms);
  return m;
}

void print_row(double t, const SI::Intrinsic_errors& e, const SI::Intrinsic_errors& linear)
{
  std::printf("%6.2f | %9.4f %9.4f | %9.4f %9.3f | %9.4f %9.3f\n", t, 100 * e.edge_length.p99,
              100 * e.edge_length.max, e.dihedral_degrees.p99, e.dihedral_degrees.max, 100 * linear.edge_length.p99,
              linear.dihedral_degrees.p99);
}

// The named parameters of the options (a hierarchy setting not given is the library's default).
auto named_parameters(const Options& o)
{
  return SI::parameters::random_seed(o.seed)
    .patches_per_node(o.patches)
    .leaf_faces(o.leaf_faces)
    .registration_policy(SI::Williams_bennamoun_registration(o.sweeps))
    .refinement_policy(SI::Selectable_refinement(o.refinement, o.refinement_iterations));
}

// A JSON number, or null where `x` is not finite (JSON has no NaN; e.g. the relative volume
// change of a mesh of no volume).
std::string json_number(double x)
{
  if(!std::isfinite(x))
    return "null";
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string json_errors(const SI::Intrinsic_errors& e)
{
  auto quantiles = [](const SI::Error_quantiles& q) {
    return "{\"p99\": " + json_number(q.p99) + ", \"p999\": " + json_number(q.p999) + ", \"max\": " +
           json_number(q.max) + "}";
  };
  return "{\"energy\": " + json_number(e.energy) + ", \"edge_length_relative\": " + quantiles(e.edge_length) +
         ", \"dihedral_degrees\": " + quantiles(e.dihedral_degrees) +
         ", \"volume_relative\": " + json_number(e.volume_relative) + "}";
}

typedef SI::Multiscale_interpolation<> Interpolation;
typedef SI::Interpolation_path<Interpolation> Path;

int run_demo(const Options& o)
{
  std::error_code ec;
  fs::create_directories(o.demo, ec);
  if(!fs::is_directory(o.demo, ec))
    throw SI::Invalid_input(o.demo + ": cannot create the demo folder");
  const std::vector<Mesh> poses = SI::tube_and_helix<Mesh>();
  // The progress of the two long phases, cleared from a terminal: the standard output
  // reports their times.
  Progress progress(Progress::mode_of(o));
  progress.begin("preprocessing");
  const Interpolation interpolation(poses, named_parameters(o));
  progress.end(false);
  std::printf("Tube (%zu vertices, %zu faces) -> helix of 3 turns; preprocessing %.1f ms\n",
              static_cast<std::size_t>(num_vertices(poses[0])), static_cast<std::size_t>(num_faces(poses[0])),
              interpolation.preprocessing_timings().splitting_ms + interpolation.preprocessing_timings().factorizing_ms);
  // The frames from one coherent path from the tube to the helix.
  progress.begin("coherent path of " + std::to_string(Path::default_samples) + " samples");
  const Path coherent(interpolation, SI::Weight_path::two_poses(),
                      SI::parameters::progress([&](double done) { progress.share(done); }));
  progress.end(false);
  std::printf("Coherent path of %zu samples: %.1f ms\n", coherent.sample_parameters().size(),
              coherent.timings().total_ms);
  std::printf("Intrinsic errors against the blended lengths and dihedral angles:\n");
  std::printf("     t | edge p99%%  edge max%% | dih p99°  dih max°  | linear blend: edge p99%% dih p99°\n");
  Frame_writer writer;
  writer.add(poses[0], (fs::path(o.demo) / "pose_tube.obj").string());
  writer.add(poses[1], (fs::path(o.demo) / "pose_helix.obj").string());
  int index = 0;
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
  // The same frames as one animation, 0.5 s each.
  const std::unique_ptr<Glb_output> glb =
    writer.start_glb((fs::path(o.demo) / "helix.glb").string(), interpolation.connectivity().faces(),
                     interpolation.number_of_vertices(), {0.0, 0.5, 1.0, 1.5, 2.0});
#endif
  for(double t : {0.0, 0.25, 0.5, 0.75, 1.0})
  {
    const std::vector<double> w{1 - t, t};
    const SI::Point_matrix x = coherent.frame(t);
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
    glb->add_frame(x);
#endif
    Mesh frame = poses[0];
    for(Mesh::Vertex_index v : vertices(frame))
      frame.point(v) = Point(x(v.idx(), 0), x(v.idx(), 1), x(v.idx(), 2));
    print_row(t, SI::intrinsic_errors(interpolation, w, x),
              SI::intrinsic_errors(interpolation, w, interpolation.linear_blend(w)));
    writer.add(frame, frame_path((fs::path(o.demo) / "frame_%04d.obj").string(), index++));
  }
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
  glb->finish();
#endif
  writer.commit();
  std::printf("Frames written to %s/frame_0000.obj .. frame_0004.obj (t = 0, 0.25, 0.5, 0.75, 1)\n", o.demo.c_str());
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
  std::printf("Animation (glTF 2.0, 0.5 s per frame) written to %s/helix.glb\n", o.demo.c_str());
#endif
  return 0;
}

// The key-frame path of --keys, checked against the options (none without --keys): read
// first, as its errors name a line and cost no interpolation.
std::unique_ptr<SI::Key_frame_path> read_keys(const Options& o)
{
  if(o.keys.empty())
    return nullptr;
  std::error_code ec;
  if(!fs::is_regular_file(o.keys, ec))
    throw SI::Invalid_input(o.keys + ": no such file");
  std::unique_ptr<SI::Key_frame_path> path(new SI::Key_frame_path(SI::read_key_frame_path(o.keys, o.key_interpolation)));
  if(path->number_of_weights() != o.poses.size())
    throw SI::Invalid_input(o.keys + ": the keys have " + std::to_string(path->number_of_weights()) + " weights for " +
                            std::to_string(o.poses.size()) + " poses");
  if(!o.glb.empty() && path->first_time() < 0)
    throw SI::Invalid_input(o.keys + ": the first key time is negative; --glb needs times >= 0 (seconds)");
  if(!o.glb.empty() && path->number_of_keys() == 1)
    throw SI::Invalid_input(o.keys + ": a single key gives every frame the same time; --glb needs at least two keys");
  return path;
}

// The weights of every frame, checked; along keys also their times (seconds).
std::vector<std::vector<double> > frame_weights(const Options& o, const SI::Key_frame_path* path,
                                                std::size_t number_of_poses, std::vector<double>& times)
{
  std::vector<std::vector<double> > frames;
  if(path)
  {
    const std::size_t n = static_cast<std::size_t>(o.frames > 0 ? o.frames : default_key_frames);
    try
    {
      times = path->sample_times(n);
      frames = path->sample(n);
    }
    catch(const SI::Invalid_input& e)
    {
      throw SI::Invalid_input(o.keys + ": " + e.what());
    }
  }
  else if(o.frames > 0)
    for(int i = 0; i < o.frames; ++i)
    {
      const double t = static_cast<double>(i) / (o.frames - 1);
      frames.push_back({1 - t, t});
    }
  else if(o.has_weights)
    frames.push_back(o.weights);
  else if(number_of_poses == 2)
    frames.push_back({1 - o.t, o.t});
  else
    throw Usage_error("give --weights for more than two poses");
  const std::string source = path ? o.keys : o.frames > 0 ? "--frames" : o.has_weights ? "--weights" : "--t";
  for(const std::vector<double>& w : frames)
    try
    {
      SI::check_weights(w, number_of_poses);
    }
    catch(const SI::Invalid_input& e)
    {
      throw SI::Invalid_input(source + ": " + e.what());
    }
  return frames;
}

#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
// The times (seconds) of the `frames` frames of the --glb animation: those of the keys
// (`key_times`), else 1/24 s apart; with --glb checked, with the animation's other
// preconditions on `pose`'s counts, before any frame is made.
std::vector<double> glb_frame_times(const Options& o, const SI::Key_frame_path* path,
                                    const std::vector<double>& key_times, std::size_t frames, const Mesh& pose)
{
  const std::vector<double> times = path ? key_times : SI::evenly_spaced_frame_times(frames, glb_frames_per_second);
  if(!o.glb.empty())
    try
    {
      SI::check_glb_animation(num_vertices(pose), num_faces(pose), times);
    }
    catch(const SI::Invalid_input& e)
    {
      throw SI::Invalid_input(o.glb + (path ? " (frame times from " + o.keys + ")" : std::string()) + ": " + e.what());
    }
  return times;
}
#endif

// The interpolation of the poses; an error about pose k names the k-th file (the others
// are about all poses together, or the options).
std::unique_ptr<Interpolation> make_interpolation(const Options& o, const std::vector<Mesh>& poses)
{
  try
  {
    return std::unique_ptr<Interpolation>(new Interpolation(poses, named_parameters(o)));
  }
  catch(const SI::Invalid_input& e)
  {
    const std::string what = e.what();
    for(std::size_t p = o.poses.size(); p-- > 0;)
    {
      const std::string tag = "pose " + std::to_string(p + 1);
      if(what.compare(0, tag.size(), tag) == 0)
        throw SI::Invalid_input(o.poses[p] + what.substr(tag.size()));
    }
    throw;
  }
}

// The frames and their times, made one at a time: along one coherent path, or each solved
// on its own (--independent-frames). Only the last frame is kept.
struct Frames
{
  SI::Point_matrix last;
  std::size_t count = 0;
  std::vector<SI::Frame_timings> timings; // independent frames
  std::vector<double> path_frame_ms;      // frames of the path
  std::unique_ptr<Path> coherent;
  std::vector<double> path_parameters; // of the frames of the path

  // Makes the next frame, of weights `w` (along the path, at its next parameter).
  void add(const Interpolation& interpolation, const std::vector<double>& w)
  {
    if(!coherent)
    {
      SI::Frame_timings t;
      last = interpolation.interpolate(w, &t);
      timings.push_back(t);
    }
    else
    {
      SI::Stopwatch clock;
      last = coherent->frame(path_parameters[count]);
      path_frame_ms.push_back(clock.lap());
    }
    ++count;
  }
};

// No frame yet, but the coherent path of the frames precomputed unless they are independent
// (or all the same, along a path of a single key). An error about the path of --keys names
// the key file.
Frames start_frames(const Options& o, const Interpolation& interpolation, const SI::Key_frame_path* path,
                    const std::vector<std::vector<double> >& weights, const std::vector<double>& times,
                    Progress& progress)
{
  Frames frames;
  const bool along_a_path = !o.independent_frames && (path ? path->number_of_keys() > 1 : o.frames > 0);
  if(!along_a_path)
    return frames;
  // A sample per frame, as many as the path may hold (the frames between samples are blends).
  const std::size_t samples =
    (std::min)((std::max)(Path::default_samples, weights.size()),
               SI::Path_settings::most_samples(interpolation.number_of_vertices()));
  progress.begin("coherent path of " + std::to_string(samples) + " samples");
  try
  {
    const SI::Weight_path weight_path = path ? SI::Weight_path::key_frames(*path) : SI::Weight_path::two_poses();
    const auto tell = [&](double done) { progress.share(done); };
    frames.coherent.reset(new Path(interpolation, weight_path, SI::parameters::path_samples(samples).progress(tell)));
  }
  catch(const SI::Invalid_input& e)
  {
    if(!path)
      throw;
    throw SI::Invalid_input(o.keys + ": " + e.what());
  }
  progress.end();
  frames.path_parameters = path ? times : frames.coherent->evenly_spaced_parameters(weights.size());
  return frames;
}

// The --timings object: stage times, and per frame the intrinsic errors `errors`.
std::string timings_json(const Options& o, const Interpolation& interpolation, const Frames& frames,
                         const std::vector<std::string>& errors)
{
  const SI::Preprocessing_timings& p = interpolation.preprocessing_timings();
  std::ostringstream s;
  s << "{\"vertices\": " << interpolation.number_of_vertices()
    << ", \"faces\": " << interpolation.connectivity().number_of_faces()
    << ", \"nodes\": " << interpolation.hierarchy().nodes().size() << ", \"preprocessing\": {\"splitting\": "
    << p.splitting_ms << ", \"factorizing\": " << p.factorizing_ms << "}";
  if(frames.coherent)
  {
    // A coherent path: its precomputation, then the time of every frame taken from it.
    const SI::Path_timings& pt = frames.coherent->timings();
    s << ", \"path\": {\"samples\": " << frames.coherent->sample_parameters().size()
      << ", \"precomputation\": " << pt.total_ms << ", \"continuation\": " << pt.continuation_ms
      << ", \"anchors\": " << pt.anchors_ms << ", \"hierarchy\": " << pt.hierarchy_ms << ", \"polish\": " << pt.polish_ms
      << ", \"frames\": [";
    for(std::size_t f = 0; f < frames.path_frame_ms.size(); ++f)
      s << (f ? ", " : "") << frames.path_frame_ms[f];
    std::vector<double> sorted = frames.path_frame_ms;
    std::sort(sorted.begin(), sorted.end());
    s << "], \"median_frame\": " << sorted[sorted.size() / 2] << "}";
  }
  else
  {
    s << ", \"frames\": [";
    for(std::size_t f = 0; f < frames.timings.size(); ++f)
      s << (f ? ", " : "") << json_stages(frames.timings[f]);
    s << "], \"median\": " << json_stages(median_timings(frames.timings));
  }
  s << ", \"refinement\": \"" << SI::refinement_method_name(o.refinement) << "\", \"errors\": [";
  for(std::size_t f = 0; f < errors.size(); ++f)
    s << (f ? ", " : "") << errors[f];
  s << "]}";
  return s.str();
}

int run(const Options& o)
{
  if(!o.output.empty())
  {
    check_output_extension(o.output);
    if(o.frames > 0 || !o.keys.empty())
      check_frame_pattern(o.output);
  }
  const std::unique_ptr<SI::Key_frame_path> path = read_keys(o);
  std::vector<Mesh> poses;
  SI::Pose_file_faces file_faces; // of the first pose: the frames are written with its faces
  for(const std::string& p : o.poses)
  {
    poses.emplace_back();
    if(poses.size() == 1)
      SI::read_pose(p, poses.back(), file_faces);
    else
      SI::read_pose(p, poses.back());
  }
  std::vector<double> times; // seconds of the frames along the keys
  const std::vector<std::vector<double> > weights = frame_weights(o, path.get(), poses.size(), times);
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
  const std::vector<double> glb_times = glb_frame_times(o, path.get(), times, weights.size(), poses[0]);
#endif
  Progress progress(Progress::mode_of(o));
  progress.begin("preprocessing");
  const std::unique_ptr<Interpolation> interpolation = make_interpolation(o, poses);
  progress.end();
  Frames frames = start_frames(o, *interpolation, path.get(), weights, times, progress);

  // Every frame is made, measured and staged before the next one.
  const bool numbered = o.frames > 0 || path;
  Frame_writer writer;
  writer.keep_file_faces(file_faces);
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
  std::unique_ptr<Glb_output> glb; // the frames of --glb, added as they are made
  if(!o.glb.empty())
    glb = writer.start_glb(o.glb, interpolation->connectivity().faces(), interpolation->number_of_vertices(),
                           glb_times);
#endif
  std::vector<std::string> errors;
  progress.begin_steps("frame");
  for(std::size_t f = 0; f < weights.size(); ++f)
  {
    frames.add(*interpolation, weights[f]);
    const SI::Point_matrix& x = frames.last;
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
    if(glb)
      glb->add_frame(x);
#endif
    Mesh frame = poses[0];
    for(Mesh::Vertex_index v : vertices(frame))
      frame.point(v) = Point(x(v.idx(), 0), x(v.idx(), 1), x(v.idx(), 2));
    if(o.timings)
      errors.push_back(json_errors(SI::intrinsic_errors(*interpolation, weights[f], x)));
    if(!o.output.empty())
      writer.add(frame, numbered ? frame_path(o.output, static_cast<int>(f)) : o.output);
    progress.step(f + 1, weights.size());
  }
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
  if(glb)
    glb->finish();
#endif
  writer.commit();
  if(o.timings)
    std::cout << timings_json(o, *interpolation, frames, errors) << std::endl;

  // One line naming what was written, e.g. "wrote 10 frames to f_0.obj .. f_9.obj and
  // a.glb (10 frames)".
  if(!o.quiet)
  {
    const std::size_t n = weights.size();
    const std::string count = std::to_string(n) + (n == 1 ? " frame" : " frames");
    std::vector<std::string> written;
    if(!o.output.empty() && !numbered)
      written.push_back(o.output);
    else if(!o.output.empty())
    {
      written.push_back(count + " to " + frame_path(o.output, 0));
      if(n > 1)
        written.back() += " .. " + frame_path(o.output, static_cast<int>(n - 1));
    }
    if(!o.glb.empty())
      written.push_back(o.glb + " (" + count + ")");
    if(o.timings)
      written.push_back("the timings to the standard output");
    std::string line = "wrote";
    for(std::size_t i = 0; i < written.size(); ++i)
      line += (i == 0 ? " " : i + 1 < written.size() ? ", " : " and ") + written[i];
    std::cerr << line << std::endl;
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  return command_line::guarded_main(
    "shape_interpolate",
    [&] {
      const Options o = parse(argc, argv);
      return o.demo.empty() ? run(o) : run_demo(o);
    },
    " (see --help)");
}

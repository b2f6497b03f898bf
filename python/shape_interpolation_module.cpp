// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

// The Python module shape_interpolation: the library's default pipeline
// (Multiscale_interpolation over CGAL::Surface_mesh), its coherent paths, metrics and glTF
// export, in numpy terms. Every function converts its arguments while it holds the GIL,
// releases the GIL for the library's work, and takes it back to make its results, so that
// Python threads run frames in parallel. Invalid_input raises ValueError and
// Numerical_failure RuntimeError, with the library's message.

#include <Shape_interpolation/Cancellation.h>
#include <Shape_interpolation/IO/Read_pose.h>
#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Shape_space/Interpolation_cursor.h>
#include <Shape_interpolation/Shape_space/Interpolation_path.h>
#include <Shape_interpolation/Version.h>
#if defined(SHAPE_INTERPOLATION_HAS_TINYGLTF)
#  include <Shape_interpolation/IO/Write_gltf.h>
#endif

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <exception>
#include <filesystem>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace py = pybind11;
namespace SI = Shape_interpolation;

namespace {

typedef CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3> Mesh;
typedef SI::Multiscale_interpolation<> Interpolation;
typedef SI::Interpolation_path<Interpolation> Path;
typedef SI::Interpolation_cursor<Interpolation> Cursor;
typedef std::vector<std::array<int, 3> > Faces;

// Every Python object holds its C++ value in a shared_ptr, and methods take that holder: a
// method of an object made by __new__ without __init__ then raises TypeError (no holder)
// instead of reading memory that was never initialised.
template <class T>
using Held = std::shared_ptr<T>;

// A read-only property of the field `field` of a held value.
template <class T, class Field>
auto member(Field T::*field)
{
  return [field](const Held<T>& self) { return (*self).*field; };
}

std::string shape_of(const py::array& a)
{
  std::string s = "(";
  for(py::ssize_t d = 0; d < a.ndim(); ++d)
    s += (d > 0 ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// The rows of an (n, 3) array of numbers as points; `name` names it in the error.
std::vector<std::array<double, 3> > point_rows(const py::handle& object, const std::string& name)
{
  const py::array a = py::array::ensure(object);
  if(!a || (a.dtype().kind() != 'f' && a.dtype().kind() != 'i' && a.dtype().kind() != 'u'))
    throw SI::Invalid_input(name + ": expected an (n, 3) array of real numbers");
  if(a.ndim() != 2 || a.shape(1) != 3)
    throw SI::Invalid_input(name + ": expected an (n, 3) array of vertex positions, got shape " + shape_of(a));
  const auto x = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  std::vector<std::array<double, 3> > rows(static_cast<std::size_t>(x.shape(0)));
  const auto view = x.unchecked<2>();
  for(py::ssize_t i = 0; i < x.shape(0); ++i)
    rows[static_cast<std::size_t>(i)] = {view(i, 0), view(i, 1), view(i, 2)};
  return rows;
}

// The faces of an (f, 3) array of `Index` (signed or unsigned, as the array's dtype is).
template <class Index>
Faces face_rows_as(const py::array& a)
{
  const auto f = py::array_t<Index, py::array::c_style | py::array::forcecast>::ensure(a);
  Faces faces(static_cast<std::size_t>(f.shape(0)));
  const auto view = f.template unchecked<2>();
  for(py::ssize_t i = 0; i < f.shape(0); ++i)
    for(int j = 0; j < 3; ++j)
    {
      const Index v = view(i, j);
      bool negative = false;
      if constexpr(std::is_signed<Index>::value)
        negative = v < 0;
      if(negative || v > static_cast<Index>(std::numeric_limits<int>::max()))
        throw SI::Invalid_input("faces: face " + std::to_string(i) + " has the vertex index " + std::to_string(v));
      faces[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = static_cast<int>(v);
    }
  return faces;
}

// An (f, 3) array of integer vertex indices; floats are refused rather than truncated.
Faces face_rows(const py::handle& object)
{
  const py::array a = py::array::ensure(object);
  if(!a || (a.dtype().kind() != 'i' && a.dtype().kind() != 'u'))
    throw SI::Invalid_input("faces: expected an (f, 3) array of integer vertex indices");
  if(a.ndim() != 2 || a.shape(1) != 3)
    throw SI::Invalid_input("faces: expected an (f, 3) array of vertex indices, got shape " + shape_of(a));
  return a.dtype().kind() == 'u' ? face_rows_as<unsigned long long>(a) : face_rows_as<long long>(a);
}

// The first `rows` rows of a Point_matrix (all when -1) as a new (rows, 3) C-ordered float64 array.
py::array_t<double> to_numpy(const SI::Point_matrix& x, Eigen::Index rows = -1)
{
  if(rows < 0)
    rows = x.rows();
  py::array_t<double> a({static_cast<py::ssize_t>(rows), py::ssize_t(3)});
  auto view = a.mutable_unchecked<2>();
  for(Eigen::Index i = 0; i < rows; ++i)
    for(int j = 0; j < 3; ++j)
      view(i, j) = x(i, j);
  return a;
}

SI::Point_matrix to_point_matrix(const py::handle& object, const std::string& name)
{
  const std::vector<std::array<double, 3> > rows = point_rows(object, name);
  SI::Point_matrix x(static_cast<Eigen::Index>(rows.size()), 3);
  for(std::size_t i = 0; i < rows.size(); ++i)
    for(int j = 0; j < 3; ++j)
      x(static_cast<Eigen::Index>(i), j) = rows[i][static_cast<std::size_t>(j)];
  return x;
}

std::vector<SI::Point_matrix> to_point_matrices(const py::sequence& frames, const std::string& name)
{
  std::vector<SI::Point_matrix> out;
  for(std::size_t i = 0; i < frames.size(); ++i)
    out.push_back(to_point_matrix(frames[i], name + " " + std::to_string(i)));
  return out;
}

py::array_t<std::int64_t> faces_to_numpy(const Faces& faces)
{
  py::array_t<std::int64_t> a({static_cast<py::ssize_t>(faces.size()), py::ssize_t(3)});
  auto view = a.mutable_unchecked<2>();
  for(std::size_t f = 0; f < faces.size(); ++f)
    for(int j = 0; j < 3; ++j)
      view(static_cast<py::ssize_t>(f), j) = faces[f][static_cast<std::size_t>(j)];
  return a;
}

// The most coordinates of the frames one call returns (2^28 doubles, 2 GiB).
constexpr std::size_t max_frame_coordinates = std::size_t(1) << 28;

// Checks that `count` frames of `vertices` vertices, returned by `call` (its name), hold at
// most max_frame_coordinates coordinates; `alternative` says how to get more frames.
void check_frame_count(const std::string& call, std::size_t count, std::size_t vertices, const std::string& alternative)
{
  const std::size_t most = max_frame_coordinates / (3 * vertices);
  if(count > most)
    throw SI::Invalid_input(call + ": " + std::to_string(count) + " frames exceed the bound of 2^28 coordinates; " +
                            "at most " + std::to_string(most) + " (" + alternative + ")");
}

// A weight vector from Python: a sequence of numbers. Weights of a NumPy floating dtype of less
// than double precision (float32, float16) are checked to sum to 1 at their own precision (to
// within 4 k epsilon of the dtype, times the largest magnitude if above 1, for k weights) and
// then divided by their sum, so that the library's check in double precision sees their
// intended sum.
std::vector<double> weight_vector(const py::handle& object)
{
  const py::array a = py::array::ensure(object);
  if(a && a.dtype().kind() == 'c') // NumPy's complex numbers would convert, dropping their imaginary parts
    throw py::type_error("weights: expected real numbers, got complex numbers (" +
                         py::str(a.dtype()).cast<std::string>() + ")");
  std::vector<double> w;
  try
  {
    w = object.cast<std::vector<double> >();
  }
  catch(const py::cast_error&)
  {
    throw py::type_error("weights: expected a sequence of numbers, got " +
                         py::str(py::type::of(object).attr("__name__")).cast<std::string>());
  }
  if(!a || a.dtype().kind() != 'f' || a.itemsize() >= 8)
    return w;
  const double epsilon = a.itemsize() == 4 ? std::numeric_limits<float>::epsilon() : std::ldexp(1., -10);
  double sum = 0, magnitude = 1;
  for(double x : w)
  {
    sum += x;
    magnitude = (std::max)(magnitude, std::abs(x));
  }
  const double tolerance = 4 * static_cast<double>(w.size()) * epsilon * magnitude;
  if(!(std::abs(sum - 1) <= tolerance))
    throw SI::Invalid_input("the weights (" + py::str(a.dtype()).cast<std::string>() + ") sum to " +
                            py::repr(py::float_(sum)).cast<std::string>() + ", not 1 within " +
                            py::repr(py::float_(tolerance)).cast<std::string>() + " (4 k epsilon of the dtype)");
  for(double& x : w)
    x /= sum;
  return w;
}

// Weight vectors from Python: a sequence of weight vectors (weight_vector()).
std::vector<std::vector<double> > weight_vectors(const py::handle& object)
{
  std::vector<std::vector<double> > out;
  for(const py::object row : py::reinterpret_borrow<py::sequence>(object)) // owned: a NumPy row is a new view
    out.push_back(weight_vector(row));
  return out;
}

// shape_interpolation.Cancelled, the exception of SI::Cancelled.
py::handle cancelled_exception;

// Runs `call()` with the GIL released, cancelled (SI::Cancellation_scope) at the library's
// checkpoints when a signal handler raises (Ctrl-C: KeyboardInterrupt, noticed on the main
// thread only), when `cancel` (a callable, or None) returns true (shape_interpolation.Cancelled)
// or when it raises (that exception). Python is asked at most every `poll_interval`.
class Cancellable_call
{
public:
  static constexpr std::chrono::milliseconds poll_interval{20};

  // `progress`: None, or a callable told the share of the work done (see report()).
  explicit Cancellable_call(py::object cancel, py::object progress = py::none())
    : m_cancel(std::move(cancel)), m_progress(std::move(progress))
  {
  }

  template <class Call>
  auto operator()(Call call)
  {
    try
    {
      if constexpr(std::is_void_v<std::invoke_result_t<Call&> >)
      {
        run(call);
        finish();
      }
      else
      {
        auto result = run(call);
        finish();
        return result;
      }
    }
    catch(const SI::Cancelled&)
    {
      if(m_error)
        m_error->restore(); // the signal handler's or the callable's exception
      else
        PyErr_SetString(cancelled_exception.ptr(), "the computation was cancelled: cancel() returned true");
      throw py::error_already_set();
    }
  }

  // The share `done` of the work is done (from any thread, the GIL released): the progress
  // callable is told it at the next poll, on the calling thread, and when the call ends.
  void report(double done) { m_share.store(done, std::memory_order_relaxed); }

private:
  // `call()` with the GIL released, in a cancellation scope that polls requested().
  template <class Call>
  auto run(Call& call)
  {
    py::gil_scoped_release release;
    const SI::Cancellation_scope scope([this] { return requested(); });
    return call();
  }

  // The call is done: the progress callable is told the last share (what it raises is raised).
  void finish()
  {
    if(!tell_progress())
      throw py::error_already_set();
  }

  bool requested()
  {
    const auto now = std::chrono::steady_clock::now();
    if(now < m_next_poll)
      return false;
    m_next_poll = now + poll_interval;
    py::gil_scoped_acquire gil;
    if(PyErr_CheckSignals() != 0 || !tell_progress())
      return stash_error();
    if(m_cancel.is_none())
      return false;
    const py::object answer = py::reinterpret_steal<py::object>(PyObject_CallNoArgs(m_cancel.ptr()));
    if(!answer)
      return stash_error();
    const int truth = PyObject_IsTrue(answer.ptr());
    return truth < 0 ? stash_error() : truth == 1;
  }

  // Tells the progress callable the share reported last, if it changed; false (a Python
  // error pending) if the callable raised. Needs the GIL.
  bool tell_progress()
  {
    const double share = m_share.load(std::memory_order_relaxed);
    if(m_progress.is_none() || share == m_told)
      return true;
    m_told = share;
    const py::object result =
      py::reinterpret_steal<py::object>(PyObject_CallOneArg(m_progress.ptr(), py::float_(share).ptr()));
    return static_cast<bool>(result);
  }

  bool stash_error()
  {
    m_error.emplace(); // takes the pending Python error
    return true;
  }

  py::object m_cancel;
  py::object m_progress;
  std::atomic<double> m_share{-1};
  double m_told = -1;
  std::optional<py::error_already_set> m_error;
  std::chrono::steady_clock::time_point m_next_poll = std::chrono::steady_clock::now();
};

// The docstring lines of the `cancel` argument.
#define CANCEL_DOC                                                                                     \
  "cancel: None, or a callable asked about every 20 ms whether to stop (True: raises Cancelled); Ctrl-C\n" \
  "raises KeyboardInterrupt. Either stops the call within about a second and changes nothing."

// The preprocessed poses, with the faces they were given (for write_glb and the add-on).
class Python_interpolation
{
public:
  Python_interpolation(const py::sequence& poses, const py::handle& faces_object, std::optional<int> patches_per_node,
                       std::optional<int> leaf_faces, int registration_sweeps, unsigned int random_seed,
                       const std::string& refinement, std::optional<int> refinement_iterations, py::object cancel)
    : m_faces(face_rows(faces_object))
  {
    if(refinement_iterations && *refinement_iterations < 0)
      throw SI::Invalid_input("refinement_iterations must be at least 0, got " +
                              std::to_string(*refinement_iterations));
    std::vector<SI::Triangle_soup> soups(poses.size());
    for(std::size_t p = 0; p < soups.size(); ++p)
    {
      soups[p].points = point_rows(poses[p], "pose " + std::to_string(p + 1));
      soups[p].triangles.reserve(m_faces.size());
      for(const std::array<int, 3>& f : m_faces)
        soups[p].triangles.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
    }
    const SI::Refinement_method method = SI::refinement_method_from_name(refinement);
    m_input_vertices = soups.empty() ? 0 : soups[0].points.size();
    m_interpolation = Cancellable_call(std::move(cancel))([&] {
      std::vector<SI::Point_matrix> points(soups.size());
      for(std::size_t p = 0; p < soups.size(); ++p) // the same faces: the same copies in every pose
      {
        SI::orient_triangle_soup(soups[p], "pose " + std::to_string(p + 1), &m_copied);
        points[p].resize(static_cast<Eigen::Index>(soups[p].points.size()), 3);
        for(std::size_t v = 0; v < soups[p].points.size(); ++v)
          points[p].row(static_cast<Eigen::Index>(v)) << soups[p].points[v][0], soups[p].points[v][1],
            soups[p].points[v][2];
        soups[p].points = std::vector<std::array<double, 3> >();
      }
      std::vector<std::array<int, 3> > faces;
      if(!soups.empty())
        for(const std::array<std::size_t, 3>& t : soups[0].triangles)
          faces.push_back({static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2])});
      return std::make_unique<Interpolation>(
        std::move(points), std::move(faces),
        SI::parameters::patches_per_node(patches_per_node)
          .leaf_faces(leaf_faces)
          .registration_policy(SI::Williams_bennamoun_registration(registration_sweeps))
          .random_seed(random_seed)
          .refinement_policy(SI::Selectable_refinement(method, refinement_iterations.value_or(-1))));
    });
  }

  const Interpolation& interpolation() const { return *m_interpolation; }
  const Faces& faces() const { return m_faces; }
  // The number of vertices given (the interpolation's, less the copies of split vertices).
  std::size_t number_of_vertices() const { return m_input_vertices; }

  // A frame of the interpolation as an array of the vertices given: without the copies.
  py::array_t<double> frame_to_numpy(const SI::Point_matrix& x) const
  {
    return to_numpy(x, static_cast<Eigen::Index>(m_input_vertices));
  }

  // Positions of the vertices given, with those of the copies appended: a frame of the
  // interpolation.
  SI::Point_matrix with_copies(const SI::Point_matrix& x) const
  {
    SI::Point_matrix out(x.rows() + static_cast<Eigen::Index>(m_copied.size()), 3);
    out.topRows(x.rows()) = x;
    for(std::size_t i = 0; i < m_copied.size(); ++i)
      out.row(x.rows() + static_cast<Eigen::Index>(i)) = x.row(static_cast<Eigen::Index>(m_copied[i]));
    return out;
  }

private:
  Faces m_faces;
  std::size_t m_input_vertices = 0;
  std::vector<std::size_t> m_copied; // the interpolation's vertex m_input_vertices + i copies m_copied[i]
  std::unique_ptr<Interpolation> m_interpolation;
};

// A coherent path, holding its interpolation alive.
struct Python_path
{
  std::shared_ptr<const Python_interpolation> owner;
  std::unique_ptr<Path> path;
};

// A live cursor, holding its interpolation alive; its calls take turns (a cursor is used by
// one thread at a time, and Python threads may share the object).
struct Python_cursor
{
  std::shared_ptr<const Python_interpolation> owner;
  std::unique_ptr<Cursor> cursor;
  std::unique_ptr<std::mutex> turn = std::make_unique<std::mutex>();

  template <class Call>
  py::array_t<double> frame_of(py::object cancel, Call call)
  {
    return owner->frame_to_numpy(Cancellable_call(std::move(cancel))([&] {
      const std::lock_guard<std::mutex> lock(*turn);
      return SI::Point_matrix(call(*cursor));
    }));
  }
};

// Replaces the constructor of `cls` by a Python function that raises TypeError when called
// on a built object, then calls the constructor: pybind11 ignores a second __init__ (the
// object would silently stay as it was), and does so in any C++ function named __init__.
void refuse_second_init(py::class_<Python_interpolation, Held<Python_interpolation> >& cls)
{
  py::dict scope;
  scope["constructor"] = cls.attr("__init__");
  scope["refuse_built"] = py::cpp_function([](const py::handle& self) {
    try
    {
      self.cast<Held<Python_interpolation> >();
    }
    catch(const py::cast_error&)
    {
      return; // not built yet
    }
    throw py::type_error("Interpolation.__init__: this Interpolation is built already; make a new one");
  });
  py::exec("def __init__(self, *args, **kwargs):\n"
           "    refuse_built(self)\n"
           "    constructor(self, *args, **kwargs)\n"
           "__init__.__doc__ = constructor.__doc__\n",
           scope);
  cls.attr("__init__") = scope["__init__"];
}

SI::Weight_path make_weight_path(const Interpolation& interpolation,
                                 const py::object& weights)
{
  if(!weights.is_none())
    return SI::Weight_path::through(weight_vectors(weights));
  if(interpolation.number_of_poses() != 2)
    throw SI::Invalid_input("a path without weights goes from pose 1 to pose 2 of two poses; these are " +
                            std::to_string(interpolation.number_of_poses()) +
                            " poses: give the weights the path goes through");
  return SI::Weight_path::two_poses();
}

py::tuple read_mesh(const std::filesystem::path& path, py::object cancel)
{
  std::error_code error;
  if(!std::filesystem::exists(path, error))
  {
    const py::object e = py::module_::import("builtins")
                           .attr("FileNotFoundError")(ENOENT, "No such file or directory", path.string());
    PyErr_SetObject(PyExc_FileNotFoundError, e.ptr());
    throw py::error_already_set();
  }
  Mesh mesh;
  Cancellable_call(std::move(cancel))([&] { SI::read_pose(path.string(), mesh); });
  SI::Point_matrix points(static_cast<Eigen::Index>(num_vertices(mesh)), 3);
  for(Mesh::Vertex_index v : mesh.vertices())
    for(int j = 0; j < 3; ++j)
      points(static_cast<Eigen::Index>(v.idx()), j) = mesh.point(v)[j];
  Faces faces;
  for(Mesh::Face_index f : mesh.faces())
  {
    std::array<int, 3> t{};
    int j = 0;
    for(Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(f), mesh))
      t[static_cast<std::size_t>(j++)] = static_cast<int>(v.idx());
    faces.push_back(t);
  }
  return py::make_tuple(to_numpy(points), faces_to_numpy(faces));
}

typedef py::class_<Python_interpolation, Held<Python_interpolation> > Interpolation_class;

// shape_interpolation.Cancelled, and the library's exceptions as Python's.
// Whether `e` was thrown because memory ran out: a std::bad_alloc nested in it (the mesh
// readers' "not enough memory to read the mesh").
bool out_of_memory_underneath(const std::exception& e)
{
  try
  {
    std::rethrow_if_nested(e);
  }
  catch(const std::bad_alloc&)
  {
    return true;
  }
  catch(...)
  {
  }
  return false;
}

void register_exceptions(py::module_& m)
{
  cancelled_exception = py::register_exception<SI::Cancelled>(m, "Cancelled");
  py::register_exception_translator([](std::exception_ptr p) {
    try
    {
      if(p)
        std::rethrow_exception(p);
    }
    catch(const SI::Invalid_input& e)
    {
      PyErr_SetString(out_of_memory_underneath(e) ? PyExc_MemoryError : PyExc_ValueError, e.what());
    }
    catch(const SI::Numerical_failure& e)
    {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
    catch(const py::cast_error& e)
    {
      // The holder caster's refusal of an object without a holder (see Held).
      if(std::string(e.what()).rfind("Unable to cast from non-held to held instance", 0) != 0)
        throw;
      PyErr_SetString(PyExc_TypeError, "the object was never initialised (made by __new__ without __init__): "
                                       "make it with its constructor or factory method");
    }
  });
}

// Python's repr of a float (the shortest string that reads back as x).
std::string float_repr(double x)
{
  return py::repr(py::float_(x)).cast<std::string>();
}

// ErrorQuantiles, IntrinsicErrors, StepRatios and step_ratios().
void bind_metrics(py::module_& m)
{
  py::class_<SI::Error_quantiles, Held<SI::Error_quantiles> >(m, "ErrorQuantiles", "Quantiles of absolute errors.")
    .def_property_readonly("p99", member(&SI::Error_quantiles::p99), "99 % of the errors are at most this")
    .def_property_readonly("p999", member(&SI::Error_quantiles::p999), "99.9 % of the errors are at most this")
    .def_property_readonly("max", member(&SI::Error_quantiles::max), "the largest error")
    .def("__repr__", [](const Held<SI::Error_quantiles>& q) {
      return "ErrorQuantiles(p99=" + float_repr(q->p99) + ", p999=" + float_repr(q->p999) +
             ", max=" + float_repr(q->max) + ")";
    });

  py::class_<SI::Intrinsic_errors, Held<SI::Intrinsic_errors> >(
    m, "IntrinsicErrors", "Intrinsic errors of one frame against its blended targets.")
    .def_property_readonly("edge_length", member(&SI::Intrinsic_errors::edge_length), "|l - l*| / l* over all edges")
    .def_property_readonly("dihedral_degrees", member(&SI::Intrinsic_errors::dihedral_degrees),
                           "|theta - theta*| in degrees over interior edges")
    .def_property_readonly("volume_relative", member(&SI::Intrinsic_errors::volume_relative),
                           "(V - V*) / V*, V* the weighted blend of the poses' signed volumes")
    .def_property_readonly("energy", member(&SI::Intrinsic_errors::energy),
                           "the intrinsic energy E = (sum_e ((l - l*)/l*)^2 + 0.25 sum_interior "
                           "(theta - theta*)^2) / edges")
    .def_property_readonly("nonfinite_coordinates", member(&SI::Intrinsic_errors::nonfinite_coordinates),
                           "number of non-finite coordinates in the frame")
    .def("__repr__", [](const Held<SI::Intrinsic_errors>& e) {
      return "IntrinsicErrors(energy=" + float_repr(e->energy) +
             ", edge_length=" + py::repr(py::cast(e->edge_length)).cast<std::string>() +
             ", dihedral_degrees=" + py::repr(py::cast(e->dihedral_degrees)).cast<std::string>() +
             ", volume_relative=" + float_repr(e->volume_relative) +
             ", nonfinite_coordinates=" + std::to_string(e->nonfinite_coordinates) + ")";
    });

  py::class_<SI::Step_ratios, Held<SI::Step_ratios> >(m, "StepRatios",
                                                      "How much the largest step of an animation stands out.")
    .def_property_readonly("rms", member(&SI::Step_ratios::rms),
                           "the largest per-step RMS vertex displacement over its median")
    .def_property_readonly("largest", member(&SI::Step_ratios::largest),
                           "the same for the largest single-vertex displacement of each step")
    .def("__repr__", [](const Held<SI::Step_ratios>& r) {
      return "StepRatios(rms=" + float_repr(r->rms) + ", largest=" + float_repr(r->largest) + ")";
    });

  m.def(
    "step_ratios",
    [](const py::sequence& frames) {
      const std::vector<SI::Point_matrix> x = to_point_matrices(frames, "frame");
      py::gil_scoped_release release;
      return SI::step_ratios(x);
    },
    py::arg("frames"),
    "The step ratios of a sequence of frames ((n, 3) arrays): about 1 along a smooth animation, large where\n"
    "a part of the mesh pops. Raises ValueError for fewer than 3 frames or frames of different sizes.");
}

// The class Interpolation: its constructor and properties.
Interpolation_class bind_interpolation(py::module_& m)
{
  Interpolation_class cls(
    m, "Interpolation",
    "Multi-scale interpolation of k >= 2 poses of one triangle mesh. The constructor preprocesses the\n"
    "poses (edge lengths, dihedral angles, the patch hierarchy, the prefactored blending systems);\n"
    "every frame then costs a fraction of that. All methods may be called from several threads at once.");
  cls
    .def(py::init<const py::sequence&, const py::handle&, std::optional<int>, std::optional<int>, int, unsigned int,
                  const std::string&, std::optional<int>, py::object>(),
         py::arg("poses"), py::arg("faces"), py::arg("patches_per_node") = py::none(), py::arg("leaf_faces") = py::none(),
         py::arg("registration_sweeps") = 4, py::arg("random_seed") = 0u,
         py::arg("refinement") = std::string(SI::refinement_method_name(SI::Selectable_refinement::default_method)),
         py::arg("refinement_iterations") = py::none(), py::kw_only(), py::arg("cancel") = py::none(),
         "poses: a list of k >= 2 (n, 3) float arrays; faces: one (f, 3) integer array, the triangles of\n"
         "every pose (an oriented manifold surface, open or closed; interpolate() gives a vertex in no face\n"
         "the linear blend of its positions; a vertex whose faces form several fans is split inside, and every\n"
         "frame has the vertices given).\n"
         "patches_per_node: seed patches per split (m of the paper), at least 2 (None: 6, the paper's;\n"
         "24 on refined meshes of 20,000 faces or more).\n"
         "leaf_faces: patches of fewer faces are leaves (0: fewer than patches_per_node, as in the paper;\n"
         "None: 0, or 192 on refined meshes of 20,000 faces or more).\n"
         "registration_sweeps: sweeps of the Williams-Bennamoun multi-registration.\n"
         "random_seed: seed of the random seed faces; equal seeds give bit-identical frames.\n"
         "refinement: 'none', 'wedge', 'gauss-newton', 'wedge+gauss-newton' or 'wedge+local-gauss-newton'.\n"
         "refinement_iterations: the refinement's iteration count K (None: the method's default).\n"
         "Raises ValueError for invalid poses, faces or parameters, RuntimeError if a system cannot be factored.\n" CANCEL_DOC)
    .def_property_readonly(
      "number_of_poses", [](const Held<Python_interpolation>& self) { return self->interpolation().number_of_poses(); },
      "the number of poses k")
    .def_property_readonly(
      "number_of_vertices",
      [](const Held<Python_interpolation>& self) { return self->number_of_vertices(); },
      "the number of vertices n of every pose")
    .def_property_readonly(
      "faces", [](const Held<Python_interpolation>& self) { return faces_to_numpy(self->faces()); },
      "the (f, 3) int64 array of faces")
    .def_property_readonly(
      "poses",
      [](const Held<Python_interpolation>& self) {
        py::list out;
        for(const SI::Point_matrix& x : self->interpolation().pose_points())
          out.append(self->frame_to_numpy(x));
        return out;
      },
      "the poses, as (n, 3) float64 arrays");
  return cls;
}

// The frames of an Interpolation: interpolate(), interpolate_frames(), path(), ...
void bind_interpolation_frames(Interpolation_class& cls)
{
  cls
    .def(
      "interpolate",
      [](const Held<Python_interpolation>& self, const py::handle& weights_object, py::object cancel) {
        const std::vector<double> weights = weight_vector(weights_object);
        return self->frame_to_numpy(
          Cancellable_call(std::move(cancel))([&] { return self->interpolation().interpolate(weights); }));
      },
      py::arg("weights"), py::kw_only(), py::arg("cancel") = py::none(),
      "The frame of `weights` (one per pose, summing to 1; values outside [0, 1] extrapolate): an (n, 3)\n"
      "float64 array. Weights (1, 0, ...) return pose 1.\n" CANCEL_DOC)
    .def(
      "interpolate_frames",
      [](const Held<Python_interpolation>& self, const py::handle& weights_object, bool independent_frames,
         py::object cancel) {
        const Py_ssize_t count = PyObject_Length(weights_object.ptr()); // checked before the weights are read
        if(count < 0)
          PyErr_Clear(); // weight_vectors() names what is wrong
        else
          check_frame_count("interpolate_frames", static_cast<std::size_t>(count),
                            self->interpolation().number_of_vertices(), "take the frames of path() one at a time");
        const std::vector<std::vector<double> > weights = weight_vectors(weights_object);
        const std::vector<SI::Point_matrix> frames = Cancellable_call(std::move(cancel))([&] {
          return self->interpolation().interpolate_frames(weights,
                                                          SI::parameters::independent_frames(independent_frames));
        });
        py::list out;
        for(const SI::Point_matrix& x : frames)
          out.append(self->frame_to_numpy(x));
        return out;
      },
      py::arg("weights"), py::arg("independent_frames") = false, py::kw_only(), py::arg("cancel") = py::none(),
      "The frames of a list of weight vectors (an animation), as a list of (n, 3) arrays: frames of one\n"
      "coherent path through the weights (Interpolation.path()), so that neighbouring frames never pop;\n"
      "with independent_frames=True, every frame is interpolate(weights[i]). The count of weight vectors\n"
      "times 3 n is at most 2**28 (2 GiB of frames), checked first.\n" CANCEL_DOC)
    .def(
      "unrefined_frame",
      [](const Held<Python_interpolation>& self, const py::handle& weights_object) {
        const std::vector<double> weights = weight_vector(weights_object);
        return self->frame_to_numpy(
          Cancellable_call(py::none())([&] { return self->interpolation().unrefined_frame(weights); }));
      },
      py::arg("weights"), "The hierarchy's frame of `weights` before the refinement (refinement='none').")
    .def(
      "linear_blend",
      [](const Held<Python_interpolation>& self, const py::handle& weights) {
        return self->frame_to_numpy(self->interpolation().linear_blend(weight_vector(weights)));
      },
      py::arg("weights"), "The weighted average of the poses' positions (for comparison).")
    .def(
      "intrinsic_errors",
      [](const Held<Python_interpolation>& self, const py::handle& weights_object, const py::handle& positions) {
        const std::vector<double> weights = weight_vector(weights_object);
        const SI::Point_matrix x = to_point_matrix(positions, "positions");
        py::gil_scoped_release release;
        SI::check_weights(weights, self->interpolation().number_of_poses());
        if(x.rows() != static_cast<Eigen::Index>(self->number_of_vertices()))
          throw SI::Invalid_input("positions: " + std::to_string(x.rows()) + " rows for a mesh of " +
                                  std::to_string(self->number_of_vertices()) + " vertices");
        return SI::intrinsic_errors(self->interpolation(), weights, self->with_copies(x));
      },
      py::arg("weights"), py::arg("positions"),
      "The errors of `positions` (an (n, 3) array, e.g. a frame) against the blended edge lengths, dihedral\n"
      "angles and volume of `weights`, and the intrinsic energy E (IntrinsicErrors.energy).")
    .def(
      "path",
      [](const Held<Python_interpolation>& self,
         const py::object& weights, std::size_t samples, std::optional<int> polish_solves, py::object cancel,
         py::object progress) {
        Python_path out;
        out.owner = self;
        const SI::Weight_path weight_path = make_weight_path(self->interpolation(), weights);
        Cancellable_call call(std::move(cancel), std::move(progress));
        out.path = call([&] {
          SI::Path_settings settings;
          settings.samples = samples;
          settings.polish_solves = polish_solves;
          return std::make_unique<Path>(
            self->interpolation(), weight_path,
            SI::parameters::path_settings(settings).progress([&call](double done) { call.report(done); }));
        });
        return out;
      },
      py::arg("weights") = py::none(), py::arg("samples") = Path::default_samples,
      py::arg("polish_solves") = py::none(), py::kw_only(), py::arg("cancel") = py::none(),
      py::arg("progress") = py::none(),
      "A coherent animation path (no pops between neighbouring frames): the polyline through the weight\n"
      "vectors `weights` (a list of at least 2, parameter s = i at weights[i]), or, when None, from pose 1\n"
      "to pose 2 of two poses (s from 0 to 1). `samples` evenly spaced samples are precomputed; Path.frame(s)\n"
      "then returns the frame at any s. `samples` times 3 n is at most 2**26 (the samples' memory), checked\n"
      "before any sample is made.\n"
      "progress: None, or a callable told the share of the precomputation done (a float in [0, 1], each\n"
      "larger than the one before, the last 1.0), on the calling thread about every 20 ms; what it raises\n"
      "ends the call.\n" CANCEL_DOC);
}

// The class Cursor, and Interpolation.cursor().
void bind_cursor(py::module_& m, Interpolation_class& cls)
{
  py::class_<Python_cursor, Held<Python_cursor> >(m, "Cursor",
                            "A live position in the shape space of an Interpolation (Interpolation.cursor()): frames\n"
                            "continued from one weight vector to the next, as under a dragged slider.")
    .def(
      "move_to",
      [](const Held<Python_cursor>& self, const py::handle& weights_object, py::object cancel) {
        const std::vector<double> weights = weight_vector(weights_object);
        return self->frame_of(std::move(cancel), [&](Cursor& c) { return c.move_to(weights); });
      },
      py::arg("weights"), py::kw_only(), py::arg("cancel") = py::none(),
      "The frame at `weights` (one per pose, summing to 1), continued from the cursor's last frame: cheap\n"
      "while the weights change a little; the first move, and one that changes a weight by more than\n"
      "jump_distance, is the independent frame interpolate(weights) instead (a jump).\n"
      "An (n, 3) float64 array. When cancelled, the cursor stays where it was.\n" CANCEL_DOC)
    .def(
      "settle",
      [](const Held<Python_cursor>& self, py::object cancel) {
        return self->frame_of(std::move(cancel), [](Cursor& c) { return c.settle(); });
      },
      py::kw_only(), py::arg("cancel") = py::none(),
      "The independent frame interpolate(weights) at the cursor's weights, rigidly fitted onto the current\n"
      "frame (what to call when a slider rests): an (n, 3) float64 array. The moves after it return to\n"
      "their own branch gradually. When cancelled, the cursor stays as it was.\n" CANCEL_DOC)
    .def_property_readonly(
      "weights",
      [](const Held<Python_cursor>& self) {
        const std::lock_guard<std::mutex> lock(*self->turn);
        return self->cursor->weights();
      },
      "the weights of the current frame (empty before the first move)")
    .def_property_readonly(
      "jump_distance", [](const Held<Python_cursor>& self) { return self->cursor->jump_distance(); },
      "the largest change of any weight that move_to() continues");
  cls.def(
    "cursor",
    [](const Held<Python_interpolation>& self, double jump_distance) {
      Python_cursor out;
      out.owner = self;
      out.cursor = std::make_unique<Cursor>(self->interpolation(), jump_distance);
      return out;
    },
    py::arg("jump_distance") = Cursor::default_jump_distance,
    "A live cursor in the shape space of the poses (Cursor): move_to(weights) and settle().");
}

// The class Path.
void bind_path(py::module_& m)
{
  py::class_<Python_path, Held<Python_path> >(m, "Path",
                                              "A coherent animation path of an Interpolation (Interpolation.path()).")
    .def_property_readonly("begin", [](const Held<Python_path>& self) { return self->path->path().begin(); },
                           "the first parameter")
    .def_property_readonly("end", [](const Held<Python_path>& self) { return self->path->path().end(); },
                           "the last parameter")
    .def_property_readonly("sample_parameters",
                           [](const Held<Python_path>& self) { return self->path->sample_parameters(); },
                           "the parameters of the precomputed samples, increasing")
    .def_property_readonly("sample_weights",
                           [](const Held<Python_path>& self) { return self->path->sample_weights(); },
                           "the pose weights of every sample")
    .def_property_readonly("pose_parameters",
                           [](const Held<Python_path>& self) { return self->path->path().pose_parameters(); },
                           "the parameters at which the path passes exactly through a pose")
    .def(
      "weights", [](const Held<Python_path>& self, double s) { return self->path->path().weights(s); }, py::arg("s"),
      "The pose weights at parameter s.")
    .def(
      "frame",
      [](const Held<Python_path>& self, double s) {
        return self->owner->frame_to_numpy(Cancellable_call(py::none())([&] { return self->path->frame(s); }));
      },
      py::arg("s"), "The frame at parameter s in [begin, end]: an (n, 3) float64 array.")
    .def(
      "frames",
      [](const Held<Python_path>& self, std::size_t count, py::object cancel) {
        if(count < 2)
          throw SI::Invalid_input("frames: the count must be at least 2, got " + std::to_string(count));
        check_frame_count("frames", count, self->owner->interpolation().number_of_vertices(),
                          "call frame(s) for each frame to write them one at a time");
        Cancellable_call call(std::move(cancel));
        py::list out;
        for(const double s : self->path->evenly_spaced_parameters(count))
          out.append(self->owner->frame_to_numpy(call([&] {
            SI::throw_if_cancelled();
            return self->path->frame(s);
          })));
        return out;
      },
      py::arg("count"), py::kw_only(), py::arg("cancel") = py::none(),
      "`count` frames at evenly spaced parameters from begin to end, both included; count times 3 n is at\n"
      "most 2**28 (2 GiB of frames), checked first.\n" CANCEL_DOC);
}

// write_glb() (when the module is built with TinyGLTF) and has_glb_export.
void bind_glb(py::module_& m)
{
#if defined(SHAPE_INTERPOLATION_HAS_TINYGLTF)
  m.def(
    "write_glb",
    [](const std::filesystem::path& path, const py::sequence& frames, const py::handle& faces_object,
       double frames_per_second, bool normals, const std::string& name, py::object cancel) {
      const std::vector<SI::Point_matrix> x = to_point_matrices(frames, "frame");
      const Faces faces = face_rows(faces_object);
      SI::Gltf_animation_options options;
      options.normals = normals;
      options.name = name;
      Cancellable_call(std::move(cancel))([&] {
        SI::write_glb(path.string(), faces, x, SI::evenly_spaced_frame_times(x.size(), frames_per_second), options);
      });
    },
    py::arg("path"), py::arg("frames"), py::arg("faces"), py::arg("frames_per_second") = 24.0,
    py::arg("normals") = true, py::arg("name") = SI::Gltf_animation_options().name, py::kw_only(),
    py::arg("cancel") = py::none(),
    "Writes `frames` ((n, 3) arrays) with `faces` as one animated glTF 2.0 binary (.glb) at `path` (a str\n"
    "or os.PathLike): the first frame is the mesh, the others morph targets switched on in turn,\n"
    "`frames_per_second` apart. The frames' data go to path + '.bin.partial' one frame at a time, the file\n"
    "to path + '.partial', which then replaces `path`: if writing fails, ValueError is raised, the partial\n"
    "files are removed and a file that was at `path` is left as it was; the same when the call is\n"
    "cancelled.\n" CANCEL_DOC);
  m.attr("has_glb_export") = true;
#else
  m.attr("has_glb_export") = false;
#endif
}

// Gives every class of `m` a __reduce_ex__ and a __reduce__ that raise TypeError, as pickling
// with protocol 2 or more already does: object.__reduce_ex__ with protocols 0 and 1 (and
// object.__reduce__) would construct pybind11's base class, which aborts the interpreter.
void refuse_pickling(py::module_& m)
{
  const py::cpp_function refuse(
    [](const py::handle& self, const py::args&) {
      const py::handle type = py::type::handle_of(self);
      throw py::type_error("cannot pickle '" + py::str(type.attr("__module__")).cast<std::string>() + "." +
                           py::str(type.attr("__qualname__")).cast<std::string>() + "' object");
    },
    py::name("__reduce_ex__"));
  for(const auto& item : m.attr("__dict__").cast<py::dict>())
  {
    const py::handle value = item.second;
    if(!PyType_Check(value.ptr()) || PyType_IsSubtype(reinterpret_cast<PyTypeObject*>(value.ptr()),
                                                      reinterpret_cast<PyTypeObject*>(PyExc_BaseException)))
      continue;
    for(const char* name : {"__reduce_ex__", "__reduce__"})
      value.attr(name) = py::reinterpret_steal<py::object>(PyInstanceMethod_New(refuse.ptr()));
  }
}

} // namespace

PYBIND11_MODULE(shape_interpolation, m)
{
  m.doc() = "Multi-scale interpolation of triangle meshes with identical combinatorics (Winkler, Drieseberg, "
            "Alexa, Hormann 2010): blended edge lengths and dihedral angles, rebuilt by hierarchical shape "
            "matching and refined towards the minimum of the intrinsic energy.\n\n"
            "Poses are (n, 3) float arrays of vertex positions, faces one (f, 3) integer array shared by all "
            "poses. Invalid input raises ValueError, a numerical failure RuntimeError, with the library's "
            "message. The GIL is released while the library works; long calls take cancel= (Cancelled) and stop on "
            "Ctrl-C (KeyboardInterrupt), changing nothing.";
  m.attr("__version__") = SHAPE_INTERPOLATION_VERSION_STRING;
  register_exceptions(m);
  m.def("read_mesh", &read_mesh, py::arg("path"), py::kw_only(), py::arg("cancel") = py::none(),
        "Reads the mesh in `path` (a str or os.PathLike; .obj, .off or .ply) in the file's vertex and face\n"
        "order, as read_pose() does: faces of more than 3 vertices become the fan of their first vertex, and\n"
        "a vertex whose faces form several fans gets a copy per further fan, after the file's vertices.\n"
        "Returns (vertices, faces): an (n, 3) float64 array and an (f, 3) int64 array of triangles.\n"
        "Raises FileNotFoundError if there is no such file, ValueError naming the file and the problem\n"
        "(unreadable, not an oriented manifold triangle mesh, ...), MemoryError naming the file when memory\n"
        "runs out.\n" CANCEL_DOC);
  bind_metrics(m);
  Interpolation_class interpolation = bind_interpolation(m);
  bind_interpolation_frames(interpolation);
  bind_cursor(m, interpolation);
  refuse_second_init(interpolation);
  bind_path(m);
  bind_glb(m);
  refuse_pickling(m);
}

// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// render_filmstrip: renders meshes (OBJ, OFF, PLY, read as read_pose() reads them, faces of
// more than 3 vertices split into the fan of their first vertex),
// e.g. the frames written by shape_interpolate, offscreen with OSMesa and tiles the pictures, in order, into one PNG.
// One camera, fitted to all the meshes together, shows every mesh, so the frames are
// comparable and the motion between them is visible.

#include "Command_line.h"

#include <Shape_interpolation/IO/Read_pose.h>


#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stb_easy_font.h>
#include <stb_image_write.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace fs = std::filesystem;
namespace SI = Shape_interpolation;
typedef std::array<double, 3> Vector;

namespace {

using command_line::parse_integer;
using command_line::parse_number;
using command_line::Usage_error;

const char* const usage =
  "usage: render_filmstrip [options] -o OUT.png MESH1 [MESH2 ...]\n"
  "Renders every mesh (OBJ, OFF, PLY) with one camera fitted to all of them and tiles the\n"
  "pictures, in the order given, into one PNG (rows of C tiles, 2-pixel separators).\n"
  "  --width W             tile width in pixels (default 320)\n"
  "  --height H            tile height in pixels (default 320)\n"
  "  --columns C           tiles per row (default: all meshes in one row)\n"
  "  --view AZ,EL          camera azimuth about the up axis and elevation, in degrees\n"
  "                        (default 30,20; 0,0 looks at the front, along -z when y is up)\n"
  "  --up x|y|z            the up axis (default y)\n"
  "  --ortho               orthographic projection (default: perspective)\n"
  "  --labels L1,L2,...    one caption per mesh, printed under it\n"
  "  -o OUT.png            the picture\n"
  "  -h, --help            this text\n"
  "  --version             the version\n";

constexpr int supersampling = 3;         // rendered at 3 x 3 samples per pixel, box-filtered
constexpr int separator_width = 2;       // pixels between tiles
constexpr double fit_margin = 1.06;      // the meshes span 1 / 1.06 of a tile
constexpr double field_of_view = 30;     // degrees: a cone that holds the bounding sphere
const float background[3] = {0.95f, 0.95f, 0.96f};
const float separator_color[3] = {0.78f, 0.78f, 0.80f};
const float label_color[3] = {0.20f, 0.20f, 0.22f};

struct Options
{
  int width = 320, height = 320, columns = 0;
  double azimuth = 30, elevation = 20;
  int up_axis = 1;
  bool orthographic = false;
  std::vector<std::string> labels, meshes;
  std::string output;
};

// A triangle mesh as glDrawElements wants it: 3 coordinates per vertex, 3 indices per triangle.
struct Mesh
{
  std::vector<double> points;
  std::vector<float> normals;
  std::vector<GLuint> triangles;
};

// The camera: an orthonormal frame (right, up, back = towards the eye), the eye, and the
// view volume (glOrtho or glFrustum bounds).
struct Camera
{
  Vector right, up, back, eye;
  double left, right_bound, bottom, top, near, far;
  bool orthographic;
};

struct Image
{
  int width, height;
  std::vector<unsigned char> rgb; // top row first
};

Options parse(int argc, char** argv)
{
  Options o;
  for(command_line::Arguments args(argc, argv, usage); args.next();)
  {
    const std::string& a = args.current();
    if(a == "--width")
      o.width = static_cast<int>(parse_integer(a, args.value(), 16, 2048));
    else if(a == "--height")
      o.height = static_cast<int>(parse_integer(a, args.value(), 16, 2048));
    else if(a == "--columns")
      o.columns = static_cast<int>(parse_integer(a, args.value(), 1, 1000));
    else if(a == "--view")
    {
      const std::vector<std::string> angles = command_line::split_list(args.value());
      if(angles.size() != 2)
        throw Usage_error("--view expects AZIMUTH,ELEVATION in degrees");
      o.azimuth = parse_number(a, angles[0]);
      o.elevation = parse_number(a, angles[1]);
      if(!(std::abs(o.elevation) < 90))
        throw Usage_error("--view: the elevation must lie strictly between -90 and 90 degrees");
    }
    else if(a == "--up")
    {
      const std::string axis = args.value();
      if(axis != "x" && axis != "y" && axis != "z")
        throw Usage_error("--up expects x, y or z, got '" + axis + "'");
      o.up_axis = axis[0] - 'x';
    }
    else if(a == "--ortho")
      o.orthographic = true;
    else if(a == "--labels")
      o.labels = command_line::split_list(args.value());
    else if(a == "-o")
      o.output = args.value();
    else if(args.is_option())
      throw Usage_error("unknown option " + a);
    else
      o.meshes.push_back(a);
  }
  if(o.meshes.empty())
    throw Usage_error("no meshes to render");
  if(o.output.empty())
    throw Usage_error("no output: give -o OUT.png");
  if(fs::path(o.output).extension() != ".png")
    throw Usage_error(o.output + ": the output must end in .png");
  if(!o.labels.empty() && o.labels.size() != o.meshes.size())
    throw Usage_error("--labels has " + std::to_string(o.labels.size()) + " captions for " +
                      std::to_string(o.meshes.size()) + " meshes");
  const int count = static_cast<int>(std::min<std::size_t>(o.meshes.size(), 1000));
  o.columns = o.columns == 0 ? count : std::min(o.columns, count);
  const std::size_t rows = (o.meshes.size() + o.columns - 1) / o.columns;
  if(o.columns * o.width > 65535 || rows * o.height > 65535)
    throw Usage_error("the filmstrip would exceed 65535 pixels; use fewer columns or smaller tiles");
  return o;
}

Vector operator-(const Vector& a, const Vector& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vector operator+(const Vector& a, const Vector& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vector operator*(double s, const Vector& a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(const Vector& a, const Vector& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vector cross(const Vector& a, const Vector& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vector normalized(const Vector& a)
{
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? (1 / n) * a : a;
}
Vector point(const Mesh& m, std::size_t v) { return {m.points[3 * v], m.points[3 * v + 1], m.points[3 * v + 2]}; }

// Area-weighted vertex normals: each triangle adds its unnormalized normal to its corners.
void compute_vertex_normals(Mesh& m)
{
  std::vector<Vector> sum(m.points.size() / 3, Vector{0, 0, 0});
  for(std::size_t t = 0; t < m.triangles.size(); t += 3)
  {
    const Vector a = point(m, m.triangles[t]), b = point(m, m.triangles[t + 1]), c = point(m, m.triangles[t + 2]);
    const Vector n = cross(b - a, c - a);
    for(int k = 0; k < 3; ++k)
      sum[m.triangles[t + k]] = sum[m.triangles[t + k]] + n;
  }
  m.normals.clear();
  for(const Vector& n : sum)
    for(double x : normalized(n))
      m.normals.push_back(static_cast<float>(x));
}

// Reads a mesh with the bounded, strict readers of read_pose(), its faces triangulated as
// read_pose() triangulates them.
Mesh read_mesh(const std::string& path)
{
  SI::Triangle_soup soup;
  SI::read_triangle_soup(path, soup);
  if(soup.points.size() > std::numeric_limits<GLuint>::max())
    throw std::runtime_error(path + ": too many vertices");
  Mesh m;
  for(const std::array<double, 3>& p : soup.points)
    m.points.insert(m.points.end(), p.begin(), p.end());
  for(const std::array<std::size_t, 3>& triangle : soup.triangles)
    for(std::size_t v : triangle)
      m.triangles.push_back(static_cast<GLuint>(v));
  compute_vertex_normals(m);
  return m;
}

// The camera looks at the center of the meshes' union bounding box from the direction given
// by azimuth and elevation, from far enough for the bounding sphere to fit the field of view;
// the view volume is then fitted to the projected vertices of all meshes, with a margin,
// leaving the lowest `label_fraction` of the tile free for captions.
Camera fit_camera(const std::vector<Mesh>& meshes, const Options& o, double label_fraction)
{
  const double inf = std::numeric_limits<double>::infinity();
  Vector lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for(const Mesh& m : meshes)
    for(std::size_t i = 0; i < m.points.size(); ++i)
    {
      lo[i % 3] = std::min(lo[i % 3], m.points[i]);
      hi[i % 3] = std::max(hi[i % 3], m.points[i]);
    }
  const Vector center = 0.5 * (lo + hi);
  const double radius = 0.5 * std::sqrt(dot(hi - lo, hi - lo));
  // The picture would be blank: nothing to frame, or a box that floats cannot draw.
  if(!(radius > 0))
    throw std::runtime_error("the meshes' vertices all coincide: nothing to frame");
  if(!(radius < 1e30))
    throw std::runtime_error("the meshes span more than 1e30: too large to render in float");

  // Axes (X, Y, Z) a cyclic permutation of (x, y, z) with Y the up axis; azimuth 0 and
  // elevation 0 look along -Z.
  Vector X{0, 0, 0}, Y{0, 0, 0}, Z{0, 0, 0};
  X[(o.up_axis + 2) % 3] = 1;
  Y[o.up_axis] = 1;
  Z[(o.up_axis + 1) % 3] = 1;
  const double az = o.azimuth * M_PI / 180, el = o.elevation * M_PI / 180;
  Camera c;
  c.orthographic = o.orthographic;
  c.back = std::cos(el) * std::sin(az) * X + std::sin(el) * Y + std::cos(el) * std::cos(az) * Z;
  c.right = normalized(cross(Y, c.back));
  c.up = cross(c.back, c.right);
  const double distance = o.orthographic ? 2 * radius : radius / std::sin(field_of_view * M_PI / 360);
  c.eye = center + distance * c.back;
  c.near = distance - 1.01 * radius;
  c.far = distance + 1.01 * radius;

  // Extent of the projected vertices: on the near plane for a perspective camera.
  double x0 = inf, x1 = -inf, y0 = inf, y1 = -inf;
  for(const Mesh& m : meshes)
    for(std::size_t v = 0; v < m.points.size() / 3; ++v)
    {
      const Vector q = point(m, v) - c.eye;
      const double scale = o.orthographic ? 1 : c.near / -dot(q, c.back);
      x0 = std::min(x0, scale * dot(q, c.right));
      x1 = std::max(x1, scale * dot(q, c.right));
      y0 = std::min(y0, scale * dot(q, c.up));
      y1 = std::max(y1, scale * dot(q, c.up));
    }
  const double aspect = static_cast<double>(o.width) / (o.height * (1 - label_fraction));
  double half_width = std::max(0.5 * fit_margin * (x1 - x0), 1e-9 * c.near);
  double half_height = std::max(0.5 * fit_margin * (y1 - y0), 1e-9 * c.near);
  half_width = std::max(half_width, half_height * aspect);
  half_height = half_width / aspect;
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  c.left = cx - half_width;
  c.right_bound = cx + half_width;
  c.top = cy + half_height;
  c.bottom = cy - half_height - 2 * half_height * label_fraction / (1 - label_fraction);
  return c;
}

// A fixed-function light rig in eye coordinates: a warm key light from the upper left, a cool
// fill light from the right, some ambient light; both sides of the faces are lit.
void set_up_lighting()
{
  const GLfloat key_position[4] = {-0.45f, 0.50f, 0.75f, 0}, key_color[4] = {0.85f, 0.83f, 0.78f, 1};
  const GLfloat fill_position[4] = {0.70f, -0.25f, 0.50f, 0}, fill_color[4] = {0.32f, 0.34f, 0.38f, 1};
  const GLfloat ambient[4] = {0.20f, 0.20f, 0.21f, 1}, specular[4] = {0.25f, 0.25f, 0.25f, 1};
  const GLfloat diffuse[4] = {0.72f, 0.73f, 0.77f, 1}, no_light[4] = {0, 0, 0, 1};
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_LIGHTING);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, key_position);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, key_color);
  glLightfv(GL_LIGHT0, GL_SPECULAR, key_color);
  glEnable(GL_LIGHT1);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_position);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_color);
  glLightfv(GL_LIGHT1, GL_SPECULAR, no_light);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  glClearColor(background[0], background[1], background[2], 1);
}

void draw_mesh(const Mesh& m, const Camera& c)
{
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if(c.orthographic)
    glOrtho(c.left, c.right_bound, c.bottom, c.top, c.near, c.far);
  else
    glFrustum(c.left, c.right_bound, c.bottom, c.top, c.near, c.far);
  // World to eye coordinates; the vertices are sent relative to the eye, in floats.
  const GLdouble view[16] = {c.right[0], c.up[0], c.back[0], 0, c.right[1], c.up[1], c.back[1], 0,
                             c.right[2], c.up[2], c.back[2], 0, 0, 0, 0, 1};
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view);
  std::vector<float> positions(m.points.size());
  for(std::size_t i = 0; i < positions.size(); ++i)
    positions[i] = static_cast<float>(m.points[i] - c.eye[i % 3]);
  glEnable(GL_LIGHTING);
  glEnable(GL_DEPTH_TEST);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, positions.data());
  glNormalPointer(GL_FLOAT, 0, m.normals.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.triangles.size()), GL_UNSIGNED_INT, m.triangles.data());
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

// Height of a caption line in stb_easy_font units, and the units' size in pixels: growing
// with the tile, the caption band taking at most a third of the tile's height.
constexpr int label_units = 12;
double label_scale(int tile_width, int tile_height)
{
  return std::min(std::max(1.0, std::sqrt(tile_width * tile_height) / 160), tile_height / (3.0 * (label_units + 2)));
}

// Draws `text` centered at the bottom of a `width` x `height` viewport.
void draw_label(const std::string& text, int width, int height, double scale)
{
  std::string buffer_text = text;
  std::vector<char> quads(1000 * (text.size() + 1));
  const int count = stb_easy_font_print(0, 0, buffer_text.data(), nullptr, quads.data(), static_cast<int>(quads.size()));
  const double text_width = scale * stb_easy_font_width(buffer_text.data());
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, height, 0, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslated(std::round(0.5 * (width - text_width)), height - scale * (label_units - 1), 0);
  glScaled(scale, scale, 1);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glColor3fv(label_color);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 16, quads.data());
  glDrawArrays(GL_QUADS, 0, 4 * count);
  glDisableClientState(GL_VERTEX_ARRAY);
}

// An OSMesa context drawing into its own RGBA buffer (bottom row first).
class Offscreen_buffer
{
public:
  Offscreen_buffer(int width, int height)
    : m_width(width), m_height(height), m_pixels(4 * static_cast<std::size_t>(width) * height),
      m_context(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr), &OSMesaDestroyContext)
  {
    if(!m_context)
      throw std::runtime_error("cannot create an OSMesa context");
    if(!OSMesaMakeCurrent(m_context.get(), m_pixels.data(), GL_UNSIGNED_BYTE, width, height))
      throw std::runtime_error("cannot render offscreen at " + std::to_string(width) + " x " +
                               std::to_string(height) + " pixels");
    GLint max_size[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_size);
    if(width > max_size[0] || height > max_size[1])
      throw std::runtime_error("OSMesa renders at most " + std::to_string(max_size[0]) + " x " +
                               std::to_string(max_size[1]) + " pixels; use smaller tiles");
    glViewport(0, 0, width, height);
  }
  int width() const { return m_width; }
  int height() const { return m_height; }
  const unsigned char* pixels() const { return m_pixels.data(); }

private:
  int m_width, m_height;
  std::vector<unsigned char> m_pixels;
  std::unique_ptr<std::remove_pointer_t<OSMesaContext>, decltype(&OSMesaDestroyContext)> m_context;
};

// Box-filters the supersampled buffer into the tile whose top left corner is (x, y), flipping
// it: the buffer's first row is the bottom one.
void copy_tile(const Offscreen_buffer& buffer, Image& image, int x, int y)
{
  const int w = buffer.width() / supersampling, h = buffer.height() / supersampling;
  for(int row = 0; row < h; ++row)
    for(int col = 0; col < w; ++col)
      for(int k = 0; k < 3; ++k)
      {
        int sum = 0;
        for(int i = 0; i < supersampling; ++i)
          for(int j = 0; j < supersampling; ++j)
          {
            const std::size_t source_row = static_cast<std::size_t>(h - 1 - row) * supersampling + i;
            sum += buffer.pixels()[4 * (source_row * buffer.width() + col * supersampling + j) + k];
          }
        const std::size_t target = static_cast<std::size_t>(y + row) * image.width + x + col;
        image.rgb[3 * target + k] = static_cast<unsigned char>((sum + supersampling * supersampling / 2) /
                                                               (supersampling * supersampling));
      }
}

Image render_filmstrip(const std::vector<Mesh>& meshes, const Options& o)
{
  const int columns = o.columns;
  const int rows = static_cast<int>((meshes.size() + columns - 1) / columns);
  Image image;
  image.width = columns * o.width + (columns - 1) * separator_width;
  image.height = rows * o.height + (rows - 1) * separator_width;
  image.rgb.resize(3 * static_cast<std::size_t>(image.width) * image.height);
  for(std::size_t i = 0; i < image.rgb.size(); ++i)
    image.rgb[i] = static_cast<unsigned char>(std::lround(255 * separator_color[i % 3]));
  for(int tile = 0; tile < rows * columns; ++tile)
    for(int y = 0; y < o.height; ++y)
      for(int x = 0; x < o.width; ++x)
      {
        const std::size_t p = static_cast<std::size_t>((tile / columns) * (o.height + separator_width) + y) *
                                image.width + (tile % columns) * (o.width + separator_width) + x;
        for(int k = 0; k < 3; ++k)
          image.rgb[3 * p + k] = static_cast<unsigned char>(std::lround(255 * background[k]));
      }

  Offscreen_buffer buffer(o.width * supersampling, o.height * supersampling);
  const double scale = label_scale(o.width, o.height) * supersampling;
  const double label_fraction = o.labels.empty() ? 0 : (label_units + 2) * scale / buffer.height();
  const Camera camera = fit_camera(meshes, o, label_fraction);
  set_up_lighting();
  for(std::size_t i = 0; i < meshes.size(); ++i)
  {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_mesh(meshes[i], camera);
    if(!o.labels.empty())
      draw_label(o.labels[i], buffer.width(), buffer.height(), scale);
    glFinish();
    const int tile = static_cast<int>(i);
    copy_tile(buffer, image, (tile % columns) * (o.width + separator_width),
              (tile / columns) * (o.height + separator_width));
  }
  return image;
}

// Encodes in memory, writes a temporary file beside the target and renames it: a failure
// leaves no partial picture.
void write_png(const Image& image, const std::string& path)
{
  std::vector<unsigned char> png;
  auto append = [](void* context, void* data, int size) {
    std::vector<unsigned char>& bytes = *static_cast<std::vector<unsigned char>*>(context);
    const unsigned char* begin = static_cast<const unsigned char*>(data);
    bytes.insert(bytes.end(), begin, begin + size);
  };
  if(!stbi_write_png_to_func(append, &png, image.width, image.height, 3, image.rgb.data(), 3 * image.width))
    throw std::runtime_error(path + ": cannot encode the PNG");
  const fs::path target(path);
  const std::string temporary =
    (target.parent_path() / (".tmp-" + target.filename().string())).string();
  std::ofstream out(temporary, std::ios::binary);
  out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  out.close();
  std::error_code ec;
  if(out)
    fs::rename(temporary, target, ec);
  if(!out || ec)
  {
    fs::remove(temporary, ec);
    throw std::runtime_error(path + ": cannot be written");
  }
}

int run(const Options& o)
{
  const fs::path folder = fs::path(o.output).parent_path();
  std::error_code ec;
  if(!folder.empty() && !fs::is_directory(folder, ec))
    throw std::runtime_error(o.output + ": the output folder does not exist");
  std::vector<Mesh> meshes;
  for(const std::string& path : o.meshes)
    meshes.push_back(read_mesh(path));
  write_png(render_filmstrip(meshes, o), o.output);
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  return command_line::guarded_main("render_filmstrip", [&] { return run(parse(argc, argv)); }, " (see --help)");
}

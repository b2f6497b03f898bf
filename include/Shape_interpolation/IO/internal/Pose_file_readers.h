// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_INTERNAL_POSE_FILE_READERS_H
#define SHAPE_INTERPOLATION_IO_INTERNAL_POSE_FILE_READERS_H

/// \file Pose_file_readers.h
/// The readers of read_pose(): OBJ, OFF (ASCII) and PLY (ASCII and binary) polygon meshes
/// from a stream of known size, strict and bounded, chosen by the file's extension, and
/// their faces triangulated into a `Triangle_soup`. Every count a file announces is checked
/// against the bytes left before anything is allocated for it, so that what a reader holds
/// stays proportional to the size of its input; text is refused at the first byte that is
/// neither printable nor white space, and at the first line longer than `max_text_line`.
/// Every message starts with the name given for the input. The formats are Obj_reader.h,
/// Off_reader.h and Ply_reader.h, on Text_scanner.h and Number_tokens.h.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/IO/Triangle_soup.h>
#include <Shape_interpolation/IO/internal/Obj_reader.h>
#include <Shape_interpolation/IO/internal/Off_reader.h>
#include <Shape_interpolation/IO/internal/Ply_reader.h>
#include <Shape_interpolation/IO/internal/Polygon_soup.h>

#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <istream>
#include <new>
#include <optional>
#include <string>
#include <system_error>

namespace Shape_interpolation {
namespace internal {

/// The mesh file formats, chosen by the file's extension (`pose_file_format()`).
enum class Pose_file_format
{
  obj,
  off,
  ply
};

/// The format of `path` by its extension (.obj, .off, .ply in any case), none if another.
inline std::optional<Pose_file_format> pose_file_format(const std::string& path)
{
  const std::size_t dot = path.find_last_of("./\\");
  if(dot == std::string::npos || path[dot] != '.')
    return std::nullopt;
  std::string extension = path.substr(dot + 1);
  for(char& c : extension)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if(extension == "obj")
    return Pose_file_format::obj;
  if(extension == "off")
    return Pose_file_format::off;
  if(extension == "ply")
    return Pose_file_format::ply;
  return std::nullopt;
}

/// Reads the mesh of `format` from `in`, which holds `size` bytes, into `soup`, a
/// cancellation checkpoint every 64 KiB of text or 65536 binary rows.
/// \throws Invalid_input naming `name`, as the format's reader, or if memory runs out (with
///         the `std::bad_alloc` nested, `std::throw_with_nested()`).
/// \throws Cancelled if a `Cancellation_scope` asks to stop.
inline void read_pose_file(std::istream& in, std::uintmax_t size, const std::string& name, Pose_file_format format,
                           Polygon_soup& soup)
{
  try
  {
    switch(format)
    {
    case Pose_file_format::obj: read_obj(in, size, name, soup); break;
    case Pose_file_format::off: read_off(in, size, name, soup); break;
    default: read_ply(in, size, name, soup);
    }
  }
  catch(const std::bad_alloc&)
  {
    soup = Polygon_soup();
    std::throw_with_nested(Invalid_input(name + ": not enough memory to read the mesh"));
  }
}

/// Reads the mesh file `path` (OBJ, OFF or PLY by its extension) into `soup`.
/// \throws Invalid_input naming `path` if it is missing, not a regular file, has another
///         extension, cannot be read, or as `read_pose_file()`.
inline void read_pose_file(const std::string& path, Polygon_soup& soup)
{
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if(!std::filesystem::exists(status))
    throw Invalid_input(path + ": no such file");
  if(std::filesystem::is_directory(status))
    throw Invalid_input(path + ": is a directory, not a mesh file");
  if(!std::filesystem::is_regular_file(status))
    throw Invalid_input(path + ": is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if(!in)
    throw Invalid_input(path + ": cannot be opened (" + std::strerror(errno) + ")");
  const std::optional<Pose_file_format> format = pose_file_format(path);
  if(!format)
    throw Invalid_input(path + ": unknown mesh file extension (supported: .obj, .off, .ply)");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if(ec)
    throw Invalid_input(path + ": cannot be read (" + ec.message() + ")");
  read_pose_file(in, size, path, *format, soup);
}

/// Reads the mesh of `format` from `in` (`size` bytes) into `soup`, its faces triangulated
/// by `fan_triangulation()` and checked.
/// \throws Invalid_input naming `name`, as the format's reader or `fan_triangulation()`.
inline void read_pose_file(std::istream& in, std::uintmax_t size, const std::string& name, Pose_file_format format,
                           Triangle_soup& soup)
{
  Polygon_soup polygons;
  read_pose_file(in, size, name, format, polygons);
  triangulate_polygon_soup(polygons, name, soup);
}

/// Reads the mesh file `path` into `soup`, its faces triangulated by `fan_triangulation()`
/// and checked.
/// \throws Invalid_input naming `path`, as `read_pose_file()` or `fan_triangulation()`.
inline void read_pose_file(const std::string& path, Triangle_soup& soup)
{
  Polygon_soup polygons;
  read_pose_file(path, polygons);
  triangulate_polygon_soup(polygons, path, soup);
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_INTERNAL_POSE_FILE_READERS_H

// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_INTERNAL_PLY_RECORDS_H
#define SHAPE_INTERPOLATION_IO_INTERNAL_PLY_RECORDS_H

/// \file Ply_records.h
/// The records of a PLY body, in the order of its header, read by an ASCII or a binary body
/// reader into a `Polygon_soup`: the coordinates of the vertex records and the vertex index
/// lists of the face records; the other properties are read and dropped.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/IO/internal/Ply_layout.h>
#include <Shape_interpolation/IO/internal/Polygon_soup.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// "name: face R", the start of a message about face R of a PLY file.
inline std::string ply_face_problem(const std::string& name, std::uintmax_t r)
{
  return name + ": face " + std::to_string(r);
}

/// The message of a PLY file `name` that ends in record `r` of `element`.
inline std::string ply_truncated(const std::string& name, const Ply_element& element, std::uintmax_t r)
{
  return name + ": the file ends in element " + quote_token(element.name) + " " + std::to_string(r) + " of " +
         std::to_string(element.count);
}

/// What the reader keeps of a PLY record: the coordinates of a vertex (0 where absent) and
/// the vertex indices of a face.
struct Ply_record
{
  std::array<double, 3> point{0, 0, 0};
  std::vector<std::size_t> polygon;

  /// Appends `v`, the next vertex index of face `r` of the PLY file `name`, to `polygon`.
  /// \throws Invalid_input naming `name` and the face if the index is negative.
  void add_vertex_index(const Ply_value& v, const std::string& name, std::uintmax_t r)
  {
    if(v.integer < 0)
      throw Invalid_input(ply_face_problem(name, r) + " refers to vertex " + std::to_string(v.integer));
    polygon.push_back(static_cast<std::size_t>(v.integer));
  }
};

/// Reads the records of the elements of `header` with `body` and appends the vertices' points
/// and the faces' polygons to `soup`. `Body` reads one record at a time:
/// `begin_record(element, r)` before record `r` of `element`, `scalar(type, element, r)`, the
/// `Ply_value` of the next scalar property, `list(property, is_face, element, r, record)`,
/// the next list property (its vertex indices added to `record` if `is_face`), and
/// `end_record()` after the record's last property. Elements without properties take no bytes.
template <class Body>
void read_ply_records(const Ply_header& header, Body& body, Polygon_soup& soup)
{
  for(std::size_t e = 0; e < header.elements.size(); ++e)
  {
    const Ply_element& element = header.elements[e];
    for(std::uintmax_t r = 0; r < element.count && !element.properties.empty(); ++r)
    {
      body.begin_record(element, r);
      Ply_record record;
      for(std::size_t k = 0; k < element.properties.size(); ++k)
      {
        const Ply_property& property = element.properties[k];
        const int role = header.roles[e][k];
        if(property.list)
          body.list(property, role == 3, element, r, record);
        else
        {
          const Ply_value v = body.scalar(property.type, element, r);
          if(role >= 0)
            record.point[role] = v.real;
        }
      }
      body.end_record();
      if(static_cast<int>(e) == header.vertex)
        soup.points.push_back(record.point);
      if(static_cast<int>(e) == header.face)
        soup.polygons.push_back(std::move(record.polygon));
    }
  }
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_INTERNAL_PLY_RECORDS_H

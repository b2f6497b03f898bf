// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Helpers of the suites that read mesh files: a temporary folder of files, and the check
// that read_pose() refuses a file with a message naming it and its defects.

#ifndef SHAPE_INTERPOLATION_TEST_MESH_FILE_CHECKS_H
#define SHAPE_INTERPOLATION_TEST_MESH_FILE_CHECKS_H

#include "Test_helpers.h"

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/IO/Read_pose.h>

#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace test_helpers {

/// A folder of mesh files in the temporary directory, named after `name` and the process,
/// removed with it.
struct Mesh_files
{
  const std::filesystem::path folder;

  explicit Mesh_files(const std::string& name)
    : folder(std::filesystem::temp_directory_path() /
             ("shape_interpolation_" + name + "_" + std::to_string(::getpid())))
  {
    std::filesystem::create_directories(folder);
  }
  Mesh_files(const Mesh_files&) = delete;
  Mesh_files& operator=(const Mesh_files&) = delete;
  ~Mesh_files()
  {
    std::error_code ec;
    std::filesystem::remove_all(folder, ec);
  }

  /// Writes `bytes` to the file `name` of the folder and returns its path.
  std::string write(const std::string& name, const std::string& bytes) const
  {
    const std::string path = (folder / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
};

/// read_pose(path) throws Invalid_input whose message starts with `path` and holds every
/// one of `defects`.
inline void check_refused(const std::string& path, const std::vector<std::string>& defects)
{
  Mesh mesh;
  try
  {
    Shape_interpolation::read_pose(path, mesh);
    BOOST_ERROR(path << ": no exception");
  }
  catch(const Shape_interpolation::Invalid_input& e)
  {
    const std::string what = e.what();
    BOOST_TEST(what.rfind(path, 0) == 0, what);
    for(const std::string& defect : defects)
      BOOST_TEST(what.find(defect) != std::string::npos, what << " (expected '" << defect << "')");
  }
}

} // namespace test_helpers

#endif // SHAPE_INTERPOLATION_TEST_MESH_FILE_CHECKS_H

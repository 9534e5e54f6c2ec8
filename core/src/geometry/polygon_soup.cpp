// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/polygon_soup.h"

#include "geometry/cgal_errors.h"
#include "hf/error_text.h"
#include "hf/file_extension.h"

#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <string>
#include <system_error>

namespace hf::detail {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;

}  // namespace

Expected<PolygonSoup> readPolygonSoup(const std::filesystem::path& path) {
  const std::string name = printable(path);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) || !std::ifstream(path).good()) {
    return makeError(ErrorCode::FileNotFound, name + ": no such readable file");
  }
  const std::string ext = lowerExtension(path);
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  installCgalHandlers();
  try {
  if (ext == ".ply") {
    ok = CGAL::IO::read_PLY(name, points, polygons, CGAL::parameters::verbose(false));
  } else if (ext == ".off") {
    ok = CGAL::IO::read_OFF(name, points, polygons, CGAL::parameters::verbose(false));
  } else if (ext == ".stl") {
    std::vector<std::array<std::size_t, 3>> triangles;
    ok = CGAL::IO::read_STL(name, points, triangles, CGAL::parameters::verbose(false));
    polygons.reserve(triangles.size());
    for (const auto& t : triangles) polygons.push_back({t[0], t[1], t[2]});
  } else {
    return makeError(ErrorCode::BadFormat,
                     name + ": unsupported mesh format '" + printable(ext) + "' (use .obj, .ply, .off, .stl)");
  }
  } catch (const CGAL::Failure_exception& e) {
    try {
      rethrowCgal(e, name);
    } catch (const InvalidInput& one) {
      return makeError(ErrorCode::BadFormat, one.what());
    }
  }
  if (!ok) {
    return makeError(ErrorCode::BadFormat, name + ": not a valid " + printable(ext.substr(1)) + " file");
  }

  PolygonSoup soup;
  soup.points.reserve(points.size());
  for (const Point& p : points) soup.points.emplace_back(p.x(), p.y(), p.z());
  soup.polygons = std::move(polygons);
  return soup;
}

}  // namespace hf::detail

// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/head_io.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hf/error_text.h"
#include "hf/exception.h"
#include "hf/geometry/mannequin.h"
#include "hf/io/mesh_io.h"

namespace hf {
namespace {

std::filesystem::path resolve(const std::string& file, const std::filesystem::path& baseDir) {
  const std::filesystem::path path(file);
  return path.is_absolute() || baseDir.empty() ? path : baseDir / path;
}

Unexpected withKey(const std::string& key, const Error& error) {
  return makeError(error.code, key + ": " + error.message);
}

}  // namespace

Expected<std::shared_ptr<const HeadModel>> loadHead(const HeadSpec& spec,
                                                    const std::filesystem::path& baseDir) {
  if (!std::isfinite(spec.scale) || spec.scale <= 0.0) {
    return makeError(ErrorCode::BadParameter, "head.scale: must be a positive number");
  }

  // The built-in head is already in metres: `scale` only converts file coordinates.
  TriangleMesh mesh;
  std::string source = "built-in mannequin";
  if (spec.mesh.empty()) {
    mesh = mannequinHead();
  } else {
    const std::filesystem::path path = resolve(spec.mesh, baseDir);
    auto read = readMesh(path, spec.scale);
    if (!read) return withKey("head.mesh", read.error());
    mesh = std::move(read).value();
    source = printable(path);
  }

  // A scalp mesh is used only when the head has no scalp group: its faces become that group.
  if (scalpGroupFaces(mesh).empty() && !spec.scalp.mesh.empty()) {
    const std::filesystem::path path = resolve(spec.scalp.mesh, baseDir);
    auto scalp = readMesh(path, spec.scale);
    if (!scalp) return withKey("head.scalp.mesh", scalp.error());
    appendMesh(mesh, scalp.value(), "scalp");
  }
  std::vector<std::int32_t> scalpFaces = scalpFacesOf(mesh, spec.scalp.rule);
  if (scalpFaces.empty()) {
    return makeError(ErrorCode::BadMesh,
                     "head.mesh: " + source + ": the hairline rule selects no scalp face");
  }

  try {
    return std::make_shared<const HeadModel>(std::move(mesh), std::move(scalpFaces));
  } catch (const InvalidInput& e) {
    return makeError(ErrorCode::BadMesh, "head.mesh: " + source + ": " + e.what());
  }
}

}  // namespace hf

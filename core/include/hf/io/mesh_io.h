// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>

#include "hf/expected.h"
#include "hf/geometry/mesh.h"

namespace hf {

/// \brief Reads a triangle mesh from OBJ, PLY, OFF or STL (chosen by extension, any case) and
/// multiplies its coordinates by `scale`. Polygons are fan-triangulated. OBJ groups (`g`, or `o`
/// when no `g` follows) become the mesh's face groups; other formats give one group "default".
/// \returns FileNotFound, BadFormat (with the line number for OBJ) or BadMesh (no faces,
///   non-finite coordinates, indices out of range) errors naming the file.
Expected<TriangleMesh> readMesh(const std::filesystem::path& path, double scale = 1.0);

/// \brief Writes `mesh` as OBJ with one `g` record per group (atomically: temp file + rename).
Expected<void> writeObjMesh(const TriangleMesh& mesh, const std::filesystem::path& path);

}  // namespace hf

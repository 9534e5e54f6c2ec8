// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hf/geometry/mesh.h"

namespace hf {

/// \brief Options of the procedural default head.
struct MannequinOptions {
  int subdivisions = 5;  ///< icosphere subdivision level; 5 gives 20,480 triangles
};

/// \brief HairFlow's own default head: a closed, genus-0 mannequin head and neck of adult
/// proportions (about 15 cm wide, 20 cm front to back, 23 cm chin to crown), in metres, +Y up,
/// facing +Z, crown near y = 0.30 and neck cut at y = 0.
///
/// Faces are in two groups, `scalp` (the hairline rule's region) and `skin`.
/// Deterministic: the same options give the same mesh.
TriangleMesh mannequinHead(const MannequinOptions& options = {});

}  // namespace hf

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <memory>

#include "hf/document/hairstyle_document.h"
#include "hf/expected.h"
#include "hf/geometry/head_model.h"

namespace hf {

/// \brief Loads the head a document names: `spec.mesh` relative to `baseDir` (the built-in
/// mannequin when empty), scaled by `spec.scale`; scalp from the mesh's `scalp` group, else
/// from `spec.scalp.mesh` (faces of that mesh are appended as the scalp), else by the hairline
/// rule.
/// \returns errors naming the file or the "head.*" key at fault.
Expected<std::shared_ptr<const HeadModel>> loadHead(const HeadSpec& spec,
                                                    const std::filesystem::path& baseDir);

}  // namespace hf

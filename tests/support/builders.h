// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "hf/document/hairstyle_document.h"
#include "hf/geometry/head_model.h"
#include "hf/geometry/mesh.h"

namespace hf::test {

/// \brief A closed icosphere of `radius` centred at `centre` (subdivision level `level`).
TriangleMesh sphereMesh(double radius, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero(),
                        int level = 3);
/// \brief A sphere head of radius 0.1 m centred at (0, 0.2, 0); its upper cap (y > 0.22) is the
/// `scalp` group.
std::shared_ptr<const HeadModel> sphereHead(int level = 4);
/// \brief The built-in mannequin head, built once and shared.
std::shared_ptr<const HeadModel> mannequinHeadModel();
/// \brief Path to a shared real head (`lps_head.obj` or `ponytail_head.obj`).
std::filesystem::path sharedHead(const std::string& name);
/// \brief A shared real head, loaded once and cached.
std::shared_ptr<const HeadModel> sharedHeadModel(const std::string& name);
/// \brief Path under the repository's data/ folder.
std::filesystem::path dataPath(const std::string& relative);

}  // namespace hf::test

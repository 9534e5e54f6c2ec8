// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hf/constraints/constraint_set.h"
#include "hf/field/vector_field.h"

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
/// \brief The folder of the shared real heads (the CMake cache variable `HF_SHARED_HEADS_DIR`).
std::filesystem::path sharedHeadsDir();
/// \brief Empty when both shared real heads are there; otherwise the one-line reason a test that
/// needs them is skipped.
std::string sharedHeadsMissing();
/// \brief Path to a shared real head (`lps_head.obj` or `ponytail_head.obj`).
std::filesystem::path sharedHead(const std::string& name);
/// \brief A shared real head, loaded once and cached.
std::shared_ptr<const HeadModel> sharedHeadModel(const std::string& name);
/// \brief Path under the repository's data/ folder.
std::filesystem::path dataPath(const std::string& relative);

}  // namespace hf::test

/// Skips the current test, with the one-line reason, when the shared real heads are missing.
/// Tests that use it are named `RealHead...`: ctest labels them `real-heads` (tests/CMakeLists.txt).
#define HF_REQUIRE_SHARED_HEADS()                                         \
  if (const std::string hfMissing = ::hf::test::sharedHeadsMissing(); \
      !hfMissing.empty())                                                 \
  GTEST_SKIP() << hfMissing

namespace hf::test {

/// \brief A grid plane i = `planeX` whose nodes outside the head are set to `vector` by `curve`.
struct SlabConstraint {
  int planeX = 0;
  Eigen::Vector3f vector = Eigen::Vector3f::UnitX();
  std::int32_t curve = 0;
};
/// \brief The constraints of `slabs` on `samples`' grid, nodes ascending; every slab's curve reached.
ConstraintSet slabConstraints(const HeadSamples& samples, const std::vector<SlabConstraint>& slabs);
/// \brief A field set to `vector` on every node outside the head (every such node constrained).
VectorField uniformField(const HeadSamples& samples, const Eigen::Vector3f& vector);

/// \brief A straight hairstyle curve rooted on `head`'s scalp at azimuth `azimuthDeg` (0: back,
/// 90: the head's left, +x) and elevation `elevationDeg` above the scalp centroid, that leaves
/// the scalp and falls `drop` metres, like hair combed down.
HairCurve fallingCurve(const HeadModel& head, double azimuthDeg, double elevationDeg = 30.0,
                       double drop = 0.15);
/// \brief A curl curve: `base` (a fallingCurve, in a vertical plane) resampled every millimetre
/// with a sine of amplitude `amplitude` and period `period` (metres of arc) added across it in
/// its plane.
HairCurve wavyCurve(const HairCurve& base, double amplitude, double period);
/// \brief A ponytail tied at the back of `head`: a 15 mm circle on the scalp and a tail that
/// leaves it and falls 15 cm.
HairCurve backPonytail(const HeadModel& head);
/// \brief A camera 1 m along +x looking at (0, 0.2, 0), +y up: the head seen from its left.
Camera sideCamera();
/// \brief A document on the built-in head with `curves` and K wisps of N strands.
HairstyleDocument documentWith(std::vector<HairCurve> curves, int wisps = 30, int strands = 20);

}  // namespace hf::test

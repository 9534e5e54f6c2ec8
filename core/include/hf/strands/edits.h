// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/document/hairstyle_document.h"
#include "hf/geometry/head_samples.h"
#include "hf/strands/curl.h"
#include "hf/strands/growth.h"
#include "hf/strands/strand_set.h"
#include "hf/strands/wisp_regions.h"

namespace hf {

// === Single-strand operations (§2.2)

/// \brief The cutting plane of §2.2.1: through the eye and the stroke, bounded to the wedge
/// between the eye rays of the stroke's first and last samples.
struct CutPlane {
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  ///< unit, (first ray) x (last ray)
  Eigen::Vector3d first = Eigen::Vector3d::UnitZ();   ///< unit eye ray of the first sample
  Eigen::Vector3d last = Eigen::Vector3d::UnitZ();    ///< unit eye ray of the last sample
};

/// \brief The cut plane of a stroke. \returns an error when the stroke is a single point.
Expected<CutPlane> cutPlaneOf(const Stroke& stroke);

/// \brief Cuts `strand` at its first crossing of `plane` inside the wedge: that point becomes
/// the new end and the nodes after it are dropped. \returns nullopt when it never crosses.
std::optional<std::vector<Eigen::Vector3d>> cutStrand(const std::vector<Eigen::Vector3d>& strand,
                                                      const CutPlane& plane);

/// \brief Drags node `node` of `strand` by `v` (§2.2.3), n being the last node's index: near
/// the end (node >= n - 1) node k moves by (k/n) v; otherwise by (k/i) v for k <= i and
/// ((n - k)/(n - i)) v for k > i. The root never moves.
std::vector<Eigen::Vector3d> dragStrand(const std::vector<Eigen::Vector3d>& strand, std::size_t node,
                                        const Eigen::Vector3d& v);

// === Replaying a document's edit list

/// \brief The outcome of one edit of the list.
struct EditReport {
  bool applied = false;
  /// Why it was not applied ("edits[2]: ..."); for an applied curl its figures
  /// (describeCurl: "curl A 6.0 mm, P 40 /m; 3 wisps now A 5.8 mm, P 41 /m"); else empty.
  std::string message;
  /// An applied curl: A and P fitted to its stroke and what its wisps' masters realised.
  std::optional<CurlSummary> curl;
};

/// \brief Masters after the edit list, and which wisps the edits touched.
struct EditResult {
  StrandSet masters;
  std::vector<bool> touched;  ///< per wisp: its master changed, so its members are rebuilt
  std::vector<EditReport> reports;  ///< one per document edit
};

/// \brief What re-generation needs: the head samples and the growth options of the document.
struct EditContext {
  const HeadSamples* samples = nullptr;
  const WispRegions* regions = nullptr;
  GrowOptions grow;
  FieldSpec field;
  double sigma = 0.985;
  Eigen::Vector3d upTarget = Eigen::Vector3d::Zero();  ///< the scalp centroid, for curling
};

/// \brief Replays `edits` in order on `masters` (one per wisp). An edit that cannot apply (no
/// wisp selected, a wisp that does not exist, a cut stroke that crosses no selected master, a
/// curl stroke without waves, curves that do not make a field) changes nothing and says why in
/// its report; disabled edits are skipped. After every edit, nodes are pushed out of the head and
/// roots stay where they were.
EditResult applyEdits(const StrandSet& masters, const std::vector<WispEdit>& edits,
                      const EditContext& context);

}  // namespace hf

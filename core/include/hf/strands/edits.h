// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/document/hairstyle_document.h"
#include "hf/geometry/head_samples.h"
#include "hf/progress.h"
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
  /// The edit's roots (WispEdit::roots) no longer name hair of this hairstyle (the regions or
  /// the head changed too much): it was not applied, and `message` says which root and why.
  bool stale = false;
};

/// \brief Masters after the edit list, and which wisps the edits touched.
struct EditResult {
  StrandSet masters;
  std::vector<bool> touched;  ///< per wisp: its master changed, so its members are rebuilt
  std::vector<EditReport> reports;  ///< one per document edit
  /// Per wisp, the path whose frames its members take (buildMembers' `frameGuides`): the
  /// master before curls and drags, node for node with it; a lone root where that is the
  /// master itself.
  StrandSet guides;
  /// The ponytails of the applied regenerate edits (§2.2.4 with a ponytail curve): their
  /// regrown masters are gathered at the tie, and the members rebuilt for them must be too.
  std::vector<CurveGeometry> ponytails;
};

/// \brief What replaying edits needs: the head samples, the regions (to resolve roots) and the
/// document's growth and field settings (a regenerate edit solves a field of its own with
/// `field.sigma` and `field.method`, builds its curves with `field`, grows with `grow`).
struct EditContext {
  const HeadSamples* samples = nullptr;
  const WispRegions* regions = nullptr;
  GrowOptions grow;
  FieldSpec field;
  Eigen::Vector3d upTarget = Eigen::Vector3d::Zero();  ///< the scalp centroid, for curling
  /// Per wisp, the frame guide of its unedited master (the path before curl curves curled it,
  /// or a lone root: the master itself); null: every master is its own guide.
  const StrandSet* guides = nullptr;
};

// === Which hair an edit chooses (issue 9, item 6)

/// \brief The scalp roots of `wisps`' masters (the first node of each), in that order, for
/// WispEdit::roots; a wisp that `masters` does not have is skipped.
std::vector<Eigen::Vector3d> wispRoots(const StrandSet& masters, const std::vector<std::int32_t>& wisps);

/// \brief Most distance (metres) of a stored root from the current scalp: farther, the head
/// changed and the edit is stale.
constexpr double kMaxRootOffScalp = 0.002;
/// \brief A stored root resolves to the region whose centre is nearest, when it is within this
/// many times that region's radius (its farthest scalp sample) of the centre; farther, stale.
constexpr double kRootReach = 1.5;

/// \brief The wisps an edit applies to now, or why it cannot say.
struct ResolvedWisps {
  std::vector<std::int32_t> wisps;  ///< sorted, without repeats
  std::string stale;                ///< empty when resolved; else one line (which root, why)
};

/// \brief The current wisps of `edit`: with roots, the wisp whose region holds each root (its
/// nearest centre, within kRootReach region radii, the root within kMaxRootOffScalp of the
/// scalp); without roots, `edit.wisps` as they are.
/// Complexity: linear in the regions' samples plus the roots times the centres near each.
ResolvedWisps resolveEditWisps(const WispEdit& edit, const WispRegions& regions, const HeadModel& head);

// === Drags as the edit list applies them (§2.2.3)

/// \brief The node of a master with `nodes` nodes that `drag` grabs: round(grab * (nodes - 1))
/// when the edit has a fraction, else its `node`; never past the last node.
std::size_t dragNode(const WispEdit& drag, std::size_t nodes);

/// \brief A segment of a dragged master longer than this many l (growth.step) and longer than
/// it was has the master resampled (see dragMaster).
constexpr double kDragResampleStretch = 1.5;

/// \brief One master as a drag edit leaves it: dragStrand at its own grabbed node (dragNode),
/// nodes pushed out of the head, and, where the drag stretched a segment past
/// kDragResampleStretch l, resampled along its length to equal segments of at most l (at most
/// max(n, grow.maxNodes) nodes) and pushed out again. `source`, when given, receives each
/// node's fractional index on `strand` (k for node k when not resampled), to move its frame
/// guide alike.
std::vector<Eigen::Vector3d> dragMaster(const std::vector<Eigen::Vector3d>& strand, const WispEdit& drag,
                                        const EditContext& context, std::vector<double>* source = nullptr);

/// \brief The drag edit of grabbing node `node` of wisp `grabbed`'s master in `masters` and
/// moving it by `translation`: applied to `wisps` plus the grabbed wisp, grabbed at that node's
/// fraction of each master's length, with the wisps' roots (wispRoots).
WispEdit makeDragEdit(const StrandSet& masters, std::vector<std::int32_t> wisps, std::int32_t grabbed,
                      std::size_t node, const Eigen::Vector3d& translation);

/// \brief `edits` with roots (wispRoots of `masters`, the hairstyle their indices name) for
/// every edit that has none, so that they keep their hair when the regions change next. An edit
/// naming a wisp that `masters` lacks keeps its indices alone.
std::vector<WispEdit> withRoots(std::vector<WispEdit> edits, const StrandSet& masters);

/// \brief What appending `drag` to the edit list makes of `masters` (the masters after the
/// earlier edits): the masters of the wisps it resolves to, in wisp order, exactly as
/// applyEdits leaves them, for showing a drag while it is made. Empty when it resolves to none.
StrandSet previewDrag(const StrandSet& masters, const WispEdit& drag, const EditContext& context);

/// \brief Replays `edits` in order on `masters` (one per wisp). Each edit applies to the wisps
/// resolveEditWisps gives it (stale roots: not applied, its report says "stale"). An edit that
/// cannot apply (no wisp selected, a wisp that does not exist, a cut stroke that crosses no
/// selected master, a curl stroke without waves, curves that do not make a field) changes
/// nothing and says why in its report; disabled edits are skipped. After every edit, nodes are
/// pushed out of the head and roots stay where they were. A regenerate edit goes through the
/// curves, constraints and field stages (buildCurves, buildConstraints, solveField) and
/// growMasters, with `progress`.
/// \throws hf::Cancelled when `progress` was cancelled during a regenerate edit.
/// \see Wang 2009, Hair modeling by vector fields, §2.2
EditResult applyEdits(const StrandSet& masters, const std::vector<WispEdit>& edits, const EditContext& context,
                      ProgressSink* progress = nullptr);

}  // namespace hf

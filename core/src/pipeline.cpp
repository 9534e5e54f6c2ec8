// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/pipeline.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "hf/document/size_budget.h"
#include "hf/exception.h"
#include "hf/io/head_io.h"
#include "hf/strands/curl.h"
#include "hf/strands/curl_owner.h"
#include "hf/strands/growth.h"
#include "hf/strands/edits.h"
#include "hf/strands/members.h"
#include "hf/strands/ponytail.h"

namespace hf {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The masters' paths before curling, as frame guides for their members (see buildMembers):
/// the grown master (resampled as its curl resampled it) of every wisp a curl curve curls, a lone root (the master is its own guide)
/// for every other wisp. applyEdits carries them through the edit list (EditResult::guides).
StrandSet curlGuides(const StrandSet& grown, const std::vector<std::int32_t>& curlOwner) {
  StrandSet guides;
  for (std::size_t w = 0; w < grown.strandCount(); ++w) {
    const bool curled = w < curlOwner.size() && curlOwner[w] >= 0;
    std::vector<Eigen::Vector3d> path(grown.begin(w), grown.begin(w) + (curled ? grown.size(w) : 1));
    guides.add(path, grown.wisp[w], true, grown.stop[w]);
  }
  return guides;
}

/// The key to blame when the grid is refused: the padding when the scalp's box alone would fit
/// at this cell, else the cell.
std::string gridKeyAtFault(const Box3& scalp, const GridSpec& spec) {
  try {
    (void)Grid::covering(scalp, spec.cell, 0.0, kMaxGridNodes);
  } catch (const InvalidInput&) {
    return "grid.cell";
  }
  return "grid.padding";
}

/// The last line of defence of "no output holds a non-finite number": a strand node or field
/// vector that is not finite is a bug, refused with one line instead of being written.
Expected<void> checkFinite(const PipelineResult& r) {
  for (const auto* set : {r.masters.get(), r.members.get()}) {
    if (set == nullptr) continue;
    for (std::size_t s = 0; s < set->strandCount(); ++s) {
      for (const Eigen::Vector3d* p = set->begin(s); p != set->begin(s) + set->size(s); ++p) {
        if (!(p->cwiseAbs().maxCoeff() < 1e30)) {
          return makeError(ErrorCode::BadDocument,
                           "internal error: a strand of wisp " + std::to_string(set->wisp[s]) +
                               " has a non-finite or huge node (please report this document)");
        }
      }
    }
  }
  if (r.field) {
    for (const Eigen::Vector3f& v : r.field->vectors) {
      if (!v.allFinite()) {
        return makeError(ErrorCode::BadDocument,
                         "internal error: the vector field has a non-finite vector (please report this document)");
      }
    }
  }
  return {};
}

/// Roots of the curves, for deciding which curl curve governs a wisp, and the seeds of their
/// own wisps: a straight or curl curve's first point; a ponytail's tie O, the centre of its
/// circle moved out along the normal, which partitionScalp projects back onto the scalp.
Eigen::Vector3d curveRoot(const CurveGeometry& curve) {
  return curve.type == CurveType::Ponytail ? curve.tiePoint : curve.points.front();
}

/// One line naming the curve that makes the grid over `covered` too big, e.g. "curves[3]: reaches
/// 2.1 m below the scalp; the grid at cell 5 mm would need 1.2e+09 nodes (limit 8388608): ...".
std::string curveReachMessage(const Box3& scalp, const Box3& covered, const std::vector<CurveGeometry>& curves,
                              const GridSpec& spec) {
  const CurveReach reach = farthestCurveReach(scalp, curves, spec.padding);
  double nodes = 1.0;
  for (int a = 0; a < 3; ++a) nodes *= std::max(2.0, std::ceil((covered.size()[a] + 2.0 * spec.padding) / spec.cell) + 1.0);
  char text[256];
  std::snprintf(text, sizeof text,
                "curves[%lld]: reaches %.2g m %s the scalp; the grid at cell %.3g mm would need %.3g nodes (limit %lld):"
                " shorten the curve or use a larger grid.cell",
                static_cast<long long>(reach.curve), reach.distance, reach.direction, spec.cell * 1000.0, nodes,
                static_cast<long long>(kMaxGridNodes));
  return text;
}

}  // namespace

const char* stageName(Stage stage) {
  switch (stage) {
    case Stage::Head: return "head";
    case Stage::Samples: return "samples";
    case Stage::Curves: return "curves";
    case Stage::Constraints: return "constraints";
    case Stage::Field: return "field";
    case Stage::Regions: return "regions";
    case Stage::Masters: return "masters";
    case Stage::Members: return "members";
    case Stage::Edits: return "edits";
    case Stage::Count: break;
  }
  return "unknown";
}

EditContext PipelineResult::editContext() const {
  EditContext context;
  context.samples = samples.get();
  context.regions = regions.get();
  context.grow = grow;
  if (head) context.upTarget = head->scalpCentroid();
  return context;
}

StrandSet PipelineResult::allStrands() const {
  StrandSet all;
  if (masters) all = *masters;
  if (members) all.append(*members);
  return all;
}

/// The last inputs and outputs of every stage.
struct Pipeline::Cache {
  HeadSpec headSpec;
  std::filesystem::path baseDir;
  std::shared_ptr<const HeadModel> head;

  std::vector<HairCurve> curveInput;
  double tieOffset = -1.0;
  double curveSpacing = -1.0;
  std::shared_ptr<const std::vector<CurveGeometry>> curves;

  std::shared_ptr<const HeadSamples> samples;  // over its grid()

  double endMagnitude = -1.0;
  std::shared_ptr<const ConstraintSet> constraints;

  double sigma = -1.0;
  std::shared_ptr<const VectorField> field;

  RegionOptions regionOptions;
  std::shared_ptr<const WispRegions> regions;

  GrowthSpec growth;
  Sampling sampling = Sampling::InverseDistance;
  std::shared_ptr<const StrandSet> grownMasters;
  std::shared_ptr<const StrandSet> masters;
  std::shared_ptr<const StrandSet> curlBases;  // grown masters, resampled where curled
  std::shared_ptr<const std::vector<std::int32_t>> curlOwner;
  std::shared_ptr<const std::vector<CurveCurl>> curls;

  WispSpec wisps;
  std::uint64_t seed = 0;
  std::shared_ptr<const StrandSet> baseMembers;  // members of the unedited masters

  std::vector<WispEdit> edits;
  std::shared_ptr<const StrandSet> editedMasters;
  std::shared_ptr<const StrandSet> members;
  std::shared_ptr<const std::vector<EditReport>> editReports;
  std::shared_ptr<const std::vector<bool>> edited;
};

Expected<void> Pipeline::validate(const HairstyleDocument& document) {
  return validateDocument(document);
}

Expected<PipelineResult> Pipeline::run(const HairstyleDocument& doc, const std::filesystem::path& baseDir,
                                       ProgressSink* progress) {
  if (auto ok = validate(doc); !ok) return Unexpected{ok.error()};
  if (!cache_) cache_ = std::make_shared<Cache>();
  Cache& c = *cache_;
  PipelineResult r;
  auto timed = [&](Stage stage, auto&& work) {
    const auto start = Clock::now();
    work();
    r.seconds[static_cast<std::size_t>(stage)] = since(start);
    r.recomputed[static_cast<std::size_t>(stage)] = true;
  };
  auto checkCancel = [&] {
    if (progress && progress->cancelled()) throw Cancelled();
  };

  // Head and its precomputed grid samples (once per head and grid).
  if (!c.head || !(c.headSpec == doc.head) || c.baseDir != baseDir) {
    Expected<std::shared_ptr<const HeadModel>> head = makeError(ErrorCode::BadMesh, "");
    timed(Stage::Head, [&] { head = loadHead(doc.head, baseDir); });
    if (!head) return Unexpected{head.error()};
    c = Cache{};
    c.head = *head;
    c.headSpec = doc.head;
    c.baseDir = baseDir;
  }
  r.head = c.head;
  checkCancel();
  // The grid over the scalp alone must fit before the curves are built (its keys are blamed
  // first); then the grid over the scalp and every curve, and its precomputed head samples
  // (once per head and grid box). Curves need only the head.
  const Box3& scalpBox = c.head->scalpBounds();
  try {
    (void)Grid::covering(scalpBox, doc.grid.cell, doc.grid.padding, kMaxGridNodes);
  } catch (const InvalidInput& e) {
    const std::string key = gridKeyAtFault(scalpBox, doc.grid);
    return makeError(ErrorCode::BadParameter, key + ": " + e.what() +
                                                  (key == "grid.cell" ? ": use a larger cell" : ": use a smaller padding"));
  }
  const double curveSpacing = std::min(0.004, 0.5 * doc.grid.cell);
  if (!c.curves || c.curveInput != doc.curves || c.tieOffset != doc.field.tieOffset || c.curveSpacing != curveSpacing) {
    std::vector<CurveGeometry> curves;
    std::optional<Error> failure;
    CurveOptions curveOptions;
    curveOptions.spacing = curveSpacing;
    curveOptions.minLength = doc.grid.cell;  // a shorter curve restyles a region it never crossed
    timed(Stage::Curves, [&] {
      for (std::size_t i = 0; i < doc.curves.size() && !failure; ++i) {
        auto g = buildCurveGeometry(doc.curves[i], i, *c.head, doc.field, curveOptions);
        if (!g) {
          failure = g.error();
        } else {
          curves.push_back(std::move(*g));
        }
      }
    });
    if (failure) return Unexpected{*failure};
    c.curves = std::make_shared<const std::vector<CurveGeometry>>(std::move(curves));
    c.curveInput = doc.curves;
    c.tieOffset = doc.field.tieOffset;
    c.curveSpacing = curveSpacing;
    c.constraints.reset();
  }
  checkCancel();
  const Box3 covered = fieldGridBox(scalpBox, *c.curves, doc.grid.cell, doc.grid.padding);
  if (auto fits = checkSizeBudget(doc, covered); !fits) return Unexpected{fits.error()};  // with the real grid
  Grid grid;
  try {
    grid = Grid::covering(covered, doc.grid.cell, doc.grid.padding, kMaxGridNodes);
  } catch (const InvalidInput&) {
    return makeError(ErrorCode::BadDocument, curveReachMessage(scalpBox, covered, *c.curves, doc.grid));
  }
  if (!c.samples || !(c.samples->grid() == grid)) {
    timed(Stage::Samples, [&] {
      CachedSamples cached = cachedHeadSamples(c.head, grid, options_.samplesCacheDir);
      c.samples = std::move(cached.samples);
      r.samplesCache = cached.outcome;
    });
    c.constraints.reset();
  }
  r.samples = c.samples;
  checkCancel();

  // Constraints -> field.
  r.curves = c.curves;
  const double endMagnitude = doc.growth.stop;
  if (!c.constraints || c.endMagnitude != endMagnitude) {
    ConstraintOptions options;
    options.endMagnitude = endMagnitude;
    timed(Stage::Constraints, [&] {
      c.constraints = std::make_shared<const ConstraintSet>(buildConstraints(*c.curves, *c.samples, options));
    });
    c.endMagnitude = endMagnitude;
    c.field.reset();
  }
  if (auto ok = checkEveryCurveConstrains(*c.constraints, "curves"); !ok) return Unexpected{ok.error()};
  r.constraints = c.constraints;
  checkCancel();
  if (!c.field || c.sigma != doc.field.sigma) {
    timed(Stage::Field, [&] {
      c.field = std::make_shared<const VectorField>(
          solveField(*c.constraints, *c.samples, FieldOptions{doc.field.sigma}, progress));
    });
    c.sigma = doc.field.sigma;
    c.masters.reset();
  }
  r.field = c.field;
  checkCancel();

  // Scalp regions and roots.
  RegionOptions regionOptions;
  regionOptions.count = doc.wisps.count;
  const long grown = std::max(1L, std::lround(doc.wisps.density * doc.wisps.strands));
  regionOptions.membersPerWisp = static_cast<int>(grown - 1);
  regionOptions.seed = doc.seed;
  for (const auto& g : *c.curves) regionOptions.curveRoots.push_back(curveRoot(g));
  if (!c.regions || c.regionOptions.count != regionOptions.count ||
      c.regionOptions.membersPerWisp != regionOptions.membersPerWisp || c.regionOptions.seed != regionOptions.seed ||
      c.regionOptions.curveRoots != regionOptions.curveRoots) {
    std::optional<Error> failure;
    timed(Stage::Regions, [&] {
      try {
        c.regions = std::make_shared<const WispRegions>(partitionScalp(*c.head, regionOptions));
      } catch (const InvalidInput& e) {
        failure = Error{ErrorCode::BadParameter, e.what()};
      }
    });
    if (failure) {
      c.regions.reset();
      return Unexpected{*failure};
    }
    c.regionOptions = regionOptions;
    c.masters.reset();
  }
  r.regions = c.regions;
  checkCancel();

  // Masters, curled where a curl curve governs their wisp (§2.1.3).
  if (!c.masters || !(c.growth == doc.growth) || c.sampling != doc.field.sampling) {
    timed(Stage::Masters, [&] {
      GrowOptions grow;
      grow.step = doc.growth.step;
      grow.stop = doc.growth.stop;
      grow.maxNodes = doc.growth.maxNodes;
      grow.sampling = doc.field.sampling;
      std::vector<std::int32_t> wispIds(c.regions->centres.size());
      for (std::size_t w = 0; w < wispIds.size(); ++w) wispIds[w] = static_cast<std::int32_t>(w);
      // Masters that pass a ponytail's tie are gathered into a round bundle (§2.1.2).
      auto grownSet = std::make_shared<const StrandSet>(gatherPonytailMasters(
          growMasters(*c.field, *c.samples, c.regions->centres, wispIds, grow, progress), *c.curves, *c.samples));
      c.grownMasters = grownSet;
      // Which hair each curl curve curls is decided on the grown paths (curl_owner.h); those
      // masters are resampled where the period needs it (resampleForCurl) and then curled.
      auto owner = std::make_shared<std::vector<std::int32_t>>(curlOwners(*c.field, *c.curves, *grownSet));
      StrandSet masters, bases;
      for (std::size_t w = 0; w < wispIds.size(); ++w) {
        std::vector<Eigen::Vector3d> pts(grownSet->begin(w), grownSet->begin(w) + grownSet->size(w));
        std::vector<Eigen::Vector3d> curledPts = pts;
        if ((*owner)[w] >= 0) {
          const CurlFit& fit = (*c.curves)[static_cast<std::size_t>((*owner)[w])].curl;
          pts = resampleForCurl(pts, fit.frequency);
          curledPts = curlStrand(pts, CurlParams{fit.amplitude, fit.frequency}, c.head->scalpCentroid());
          for (std::size_t k = 1; k < curledPts.size(); ++k) curledPts[k] = c.samples->pushOut(curledPts[k], grow.clearance);
        }
        masters.add(curledPts, grownSet->wisp[w], true, grownSet->stop[w]);
        bases.add(pts, grownSet->wisp[w], true, grownSet->stop[w]);
      }
      c.curlBases = std::make_shared<const StrandSet>(std::move(bases));
      auto curls = std::make_shared<std::vector<CurveCurl>>();
      for (std::size_t k = 0; k < c.curves->size(); ++k) {
        const CurveGeometry& g = (*c.curves)[k];
        if (g.type != CurveType::Curl) continue;
        std::vector<std::vector<Eigen::Vector3d>> curled;
        for (std::size_t w = 0; w < wispIds.size(); ++w) {
          if ((*owner)[w] == static_cast<std::int32_t>(k)) curled.emplace_back(masters.begin(w), masters.begin(w) + masters.size(w));
        }
        curls->push_back({k, summariseCurl(CurlParams{g.curl.amplitude, g.curl.frequency}, curled)});
      }
      c.curls = std::move(curls);
      c.masters = std::make_shared<const StrandSet>(std::move(masters));
      c.curlOwner = owner;
    });
    c.growth = doc.growth;
    c.sampling = doc.field.sampling;
    c.baseMembers.reset();
  }
  r.grownMasters = c.grownMasters;
  r.curlOwner = c.curlOwner;
  r.curls = c.curls;
  checkCancel();

  MemberOptions memberOptions;
  memberOptions.lengthSpread = doc.wisps.lengthSpread;
  memberOptions.deviation = doc.wisps.deviation;
  memberOptions.twistDegrees = doc.wisps.twist;
  memberOptions.seed = doc.seed;
  if (!c.baseMembers || !(c.wisps == doc.wisps) || c.seed != doc.seed) {
    timed(Stage::Members, [&] {
      const StrandSet guides = curlGuides(*c.curlBases, *c.curlOwner);
      c.baseMembers = std::make_shared<const StrandSet>(gatherPonytailMembers(
          buildMembers(*c.masters, *c.regions, *c.samples, memberOptions, progress, nullptr, &guides), *c.masters,
          *c.curves, *c.samples));
    });
    c.wisps = doc.wisps;
    c.seed = doc.seed;
    c.members.reset();
  }
  checkCancel();

  // The edit list (§2.2), replayed on the masters; only touched wisps get new members.
  if (!c.members || c.edits != doc.edits) {
    timed(Stage::Edits, [&] {
      if (doc.edits.empty()) {
        c.editedMasters = c.masters;
        c.members = c.baseMembers;
        c.editReports = std::make_shared<const std::vector<EditReport>>();
        c.edited = std::make_shared<const std::vector<bool>>(c.masters->strandCount(), false);
        return;
      }
      EditContext context;
      context.samples = c.samples.get();
      context.regions = c.regions.get();
      context.grow.step = doc.growth.step;
      context.grow.stop = doc.growth.stop;
      context.grow.maxNodes = doc.growth.maxNodes;
      context.grow.sampling = doc.field.sampling;
      context.field = doc.field;
      context.sigma = doc.field.sigma;
      context.upTarget = c.head->scalpCentroid();
      const StrandSet guides = curlGuides(*c.curlBases, *c.curlOwner);
      context.guides = &guides;
      EditResult edited = applyEdits(*c.masters, doc.edits, context);
      auto masters = std::make_shared<const StrandSet>(std::move(edited.masters));
      const StrandSet rebuilt = gatherPonytailMembers(
          buildMembers(*masters, *c.regions, *c.samples, memberOptions, progress, &edited.touched, &edited.guides),
          *masters, *c.curves, *c.samples);
      c.members = std::make_shared<const StrandSet>(
          spliceMembers(*c.baseMembers, rebuilt, edited.touched, masters->strandCount()));
      c.editedMasters = std::move(masters);
      c.editReports = std::make_shared<const std::vector<EditReport>>(std::move(edited.reports));
      c.edited = std::make_shared<const std::vector<bool>>(std::move(edited.touched));
    });
    c.edits = doc.edits;
  }
  r.grow.step = doc.growth.step;
  r.grow.stop = doc.growth.stop;
  r.grow.maxNodes = doc.growth.maxNodes;
  r.grow.sampling = doc.field.sampling;
  r.masters = c.editedMasters;
  r.editReports = c.editReports;
  r.edited = c.edited;
  r.members = c.members;
  if (auto ok = checkFinite(r); !ok) return Unexpected{ok.error()};
  return r;
}

Expected<HairstyleDocument> withWispCount(Pipeline& pipeline, const HairstyleDocument& document, int count,
                                          const std::filesystem::path& baseDir) {
  HairstyleDocument out = document;
  out.wisps.count = count;
  if (count == document.wisps.count) return out;
  bool unpinned = false;
  for (const WispEdit& edit : document.edits) unpinned = unpinned || (edit.roots.empty() && !edit.wisps.empty());
  if (!unpinned) return out;
  // A document that does not run as saved (say, over the memory budget at its own count) is
  // run at `count` with its indices, as before roots existed.
  if (!validateDocument(document)) return out;
  auto as = pipeline.run(document, baseDir);
  if (!as) return out;
  out.edits = withRoots(document.edits, *as->masters);
  return out;
}

}  // namespace hf

// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "hf/constraints/curves.h"
#include "hf/document/size_budget.h"
#include "hf/assert.h"
#include "hf/exception.h"
#include "hf/field/field_grid.h"
#include "hf/field/field_method.h"
#include "hf/io/head_io.h"
#include "hf/strands/edited_hair.h"
#include "hf/strands/masters.h"
#include "hf/strands/wisp_members.h"

namespace hf {
namespace {

using Clock = std::chrono::steady_clock;
template <class T>
using Ptr = std::shared_ptr<const T>;
using Curves = std::vector<CurveGeometry>;

// === The stage table
//
// One key per stage, naming everything the stage reads: document values, and the results of
// the stages upstream by identity (a recomputed stage's result is a new object). A stage is
// recomputed exactly when its key differs from the key its cached result was computed with,
// so invalidation follows from the keys: a changed document value makes its readers stale, a
// recomputed stage makes its readers stale, and nothing else does.

struct HeadKey {
  HeadSpec head;
  std::filesystem::path baseDir;
  bool operator==(const HeadKey&) const = default;
};

/// The head stage's key: the base folder counts only when a mesh path is relative.
HeadKey headKeyOf(const HeadSpec& spec, const std::filesystem::path& baseDir) {
  const auto relative = [](const std::string& mesh) { return !mesh.empty() && std::filesystem::path(mesh).is_relative(); };
  return {spec, relative(spec.mesh) || relative(spec.scalp.mesh) ? baseDir : std::filesystem::path()};
}
struct CurvesKey {
  Ptr<HeadModel> head;
  std::vector<HairCurve> curves;
  double tieOffset = 0.0;  // field.tie_offset
  double cell = 0.0;       // grid.cell: the resampling step and the shortest curve
  bool operator==(const CurvesKey&) const = default;
};
struct SamplesKey {
  Ptr<HeadModel> head;
  Grid grid;  // from grid.cell, grid.padding and the box of the scalp and the curves
  bool operator==(const SamplesKey&) const = default;
};
struct ConstraintsKey {
  Ptr<Curves> curves;
  Ptr<HeadSamples> samples;
  double endMagnitude = 0.0;  // growth.stop
  bool operator==(const ConstraintsKey&) const = default;
};
struct FieldKey {
  Ptr<ConstraintSet> constraints;
  Ptr<HeadSamples> samples;
  double sigma = 0.0;  // field.sigma
  FieldMethod method = FieldMethod::Propagation;  // field.method
  bool operator==(const FieldKey&) const = default;
};
struct RegionsKey {
  Ptr<HeadModel> head;
  int count = 0;           // wisps.count
  int membersPerWisp = 0;  // wisps.strands x wisps.density - 1
  std::uint64_t seed = 0;
  std::vector<Eigen::Vector3d> curveRoots;  // from the curves
  bool operator==(const RegionsKey&) const = default;
};
struct MastersKey {
  Ptr<VectorField> field;
  Ptr<HeadSamples> samples;
  Ptr<WispRegions> regions;
  Ptr<Curves> curves;
  GrowthSpec growth;
  Sampling sampling = Sampling::InverseDistance;  // field.sampling
  bool operator==(const MastersKey&) const = default;
};
struct CurlKey {
  Ptr<StrandSet> masters;
  Ptr<VectorField> field;
  Ptr<Curves> curves;
  Ptr<HeadSamples> samples;
  Ptr<HeadModel> head;  // the scalp centroid: the curl frames' "up"
  bool operator==(const CurlKey&) const = default;
};
struct MembersKey {
  Ptr<CurledMasters> curl;
  Ptr<WispRegions> regions;
  Ptr<HeadSamples> samples;
  Ptr<Curves> curves;
  WispSpec wisps;
  std::uint64_t seed = 0;
  bool operator==(const MembersKey&) const = default;
};
struct EditsKey {
  Ptr<CurledMasters> curl;
  Ptr<StrandSet> members;
  Ptr<WispRegions> regions;
  Ptr<HeadSamples> samples;
  Ptr<Curves> curves;
  Ptr<HeadModel> head;
  std::vector<WispEdit> edits;
  GrowthSpec growth;
  FieldSpec field;
  WispSpec wisps;
  std::uint64_t seed = 0;
  bool operator==(const EditsKey&) const = default;
};

/// What the edits stage hands on (the members and masters unedited when there are no edits).
struct EditsOutput {
  Ptr<StrandSet> masters;
  Ptr<StrandSet> members;
  Ptr<std::vector<EditReport>> reports;
  Ptr<std::vector<bool>> edited;
};

/// A stage's cached result and the key it was computed with.
template <class Key, class Value>
struct Slot {
  Key key;
  Ptr<Value> value;
};

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// Roots of the curves, for the regions (the seeds of the curves' own wisps): a straight or
/// curl curve's first point; a ponytail's tie O, the centre of its circle moved out along the
/// normal, which partitionScalp projects back onto the scalp.
Eigen::Vector3d curveRoot(const CurveGeometry& curve) {
  return curve.type == CurveType::Ponytail ? curve.tiePoint : curve.points.front();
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

}  // namespace

GrowOptions growOptionsOf(const HairstyleDocument& doc) {
  GrowOptions grow;
  grow.step = doc.growth.step;
  grow.stop = doc.growth.stop;
  grow.maxNodes = doc.growth.maxNodes;
  grow.sampling = doc.field.sampling;
  return grow;
}

MemberOptions memberOptionsOf(const HairstyleDocument& doc) {
  MemberOptions options;
  options.lengthSpread = doc.wisps.lengthSpread;
  options.deviation = doc.wisps.deviation;
  options.twistDegrees = doc.wisps.twist;
  options.seed = doc.seed;
  return options;
}

const char* stageName(Stage stage) {
  switch (stage) {
    case Stage::Head: return "head";
    case Stage::Samples: return "samples";
    case Stage::Curves: return "curves";
    case Stage::Constraints: return "constraints";
    case Stage::Field: return "field";
    case Stage::Regions: return "regions";
    case Stage::Masters: return "masters";
    case Stage::Curl: return "curl";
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

/// Every stage's last result and the key it was computed with.
struct Pipeline::Cache {
  Slot<HeadKey, HeadModel> head;
  Slot<CurvesKey, Curves> curves;
  Slot<SamplesKey, HeadSamples> samples;
  Slot<ConstraintsKey, ConstraintSet> constraints;
  Slot<FieldKey, MethodField> field;
  Slot<RegionsKey, WispRegions> regions;
  Slot<MastersKey, StrandSet> masters;
  Slot<CurlKey, CurledMasters> curl;
  Slot<MembersKey, StrandSet> members;
  Slot<EditsKey, EditsOutput> edits;
};

namespace {

/// One run: the stages in data-flow order over a copy of the cache (`next`), which the
/// pipeline keeps only when every stage succeeded.
template <class Cache>
class Run {
 public:
  Run(const HairstyleDocument& doc, const std::filesystem::path& baseDir, const PipelineOptions& options,
      ProgressSink* progress, Cache& next)
      : doc_(doc), baseDir_(baseDir), options_(options), progress_(progress), c_(next) {}

  Expected<PipelineResult> stages() {
    for (auto step : {&Run::head, &Run::curves, &Run::samples, &Run::constraints, &Run::field, &Run::regions,
                      &Run::masters, &Run::curl, &Run::members, &Run::edits}) {
      if (auto ok = (this->*step)(); !ok) return Unexpected{ok.error()};
    }
    r_.grow = growOptionsOf(doc_);
    if (auto ok = checkFinite(r_); !ok) return Unexpected{ok.error()};
    return std::move(r_);
  }

 private:
  /// Brings `slot` up to date with `key`: computes it (timed, after a cancellation check) when
  /// the key differs from the cached one. `compute` returns Expected<Ptr<Value>>.
  template <class Key, class Value, class Compute>
  Expected<void> refresh(Stage stage, Slot<Key, Value>& slot, Key key, Compute&& compute) {
    if (progress_ && progress_->cancelled()) throw Cancelled();
    if (slot.value && slot.key == key) return {};
    const auto start = Clock::now();
    Expected<Ptr<Value>> value = compute();
    r_.seconds[static_cast<std::size_t>(stage)] = since(start);
    r_.recomputed[static_cast<std::size_t>(stage)] = true;
    if (!value) return Unexpected{value.error()};
    slot.value = std::move(*value);
    slot.key = std::move(key);
    return {};
  }

  Expected<void> head() {
    auto ok = refresh(Stage::Head, c_.head, headKeyOf(doc_.head, baseDir_), [&] { return loadHead(doc_.head, baseDir_); });
    r_.head = c_.head.value;
    if (!ok) return ok;
    // The grid over the scalp alone must fit before the curves are built (its keys are blamed first).
    return checkScalpGrid(r_.head->scalpBounds(), doc_.grid);
  }

  Expected<void> curves() {
    CurvesKey key{r_.head, doc_.curves, doc_.field.tieOffset, doc_.grid.cell};
    auto ok = refresh(Stage::Curves, c_.curves, std::move(key), [&]() -> Expected<Ptr<Curves>> {
      CurveOptions options;
      options.spacing = std::min(0.004, 0.5 * doc_.grid.cell);
      options.minLength = doc_.grid.cell;  // a shorter curve restyles a region it never crossed
      options.headClearance = 0.5 * doc_.grid.cell;  // samples inside the head go onto its surface
      auto curves = buildCurves(doc_.curves, *r_.head, doc_.field, options);
      if (!curves) return Unexpected{curves.error()};
      return std::make_shared<const Curves>(std::move(*curves));
    });
    r_.curves = c_.curves.value;
    return ok;
  }

  Expected<void> samples() {
    // The grid over the scalp and every curve, checked against the memory budget first.
    const Box3& scalp = r_.head->scalpBounds();
    const Box3 covered = fieldGridBox(scalp, *r_.curves, doc_.grid.cell, doc_.grid.padding);
    if (auto fits = checkSizeBudget(doc_, covered); !fits) return fits;
    auto grid = fieldGrid(scalp, covered, *r_.curves, doc_.grid);
    if (!grid) return Unexpected{grid.error()};
    auto ok = refresh(Stage::Samples, c_.samples, SamplesKey{r_.head, *grid}, [&] {
      CachedSamples cached = cachedHeadSamples(r_.head, *grid, options_.samplesCacheDir);
      r_.samplesCache = cached.outcome;
      return Expected<Ptr<HeadSamples>>(std::move(cached.samples));
    });
    r_.samples = c_.samples.value;
    return ok;
  }

  Expected<void> constraints() {
    ConstraintsKey key{r_.curves, r_.samples, doc_.growth.stop};
    auto ok = refresh(Stage::Constraints, c_.constraints, std::move(key), [&]() -> Expected<Ptr<ConstraintSet>> {
      ConstraintOptions options;
      options.endMagnitude = doc_.growth.stop;
      auto set = std::make_shared<const ConstraintSet>(buildConstraints(*r_.curves, *r_.samples, options));
      if (auto every = checkEveryCurveConstrains(*set, "curves"); !every) return Unexpected{every.error()};
      return set;
    });
    r_.constraints = c_.constraints.value;
    return ok;
  }

  Expected<void> field() {
    FieldKey key{r_.constraints, r_.samples, doc_.field.sigma, doc_.field.method};
    auto ok = refresh(Stage::Field, c_.field, std::move(key), [&] {
      return Expected<Ptr<MethodField>>(std::make_shared<const MethodField>(
          solveMethodField(*r_.constraints, *r_.samples, doc_.field, progress_)));
    });
    if (!ok) return ok;
    const Ptr<MethodField>& solved = c_.field.value;
    r_.field = Ptr<VectorField>(solved, &solved->field);
    r_.propagatedField = solved->propagated ? Ptr<VectorField>(solved, &*solved->propagated) : r_.field;
    r_.laplace = solved->laplace;
    return {};
  }

  Expected<void> regions() {
    RegionOptions options;
    options.count = doc_.wisps.count;
    const long grown = std::max(1L, std::lround(doc_.wisps.density * doc_.wisps.strands));
    options.membersPerWisp = static_cast<int>(grown - 1);
    options.seed = doc_.seed;
    for (const auto& g : *r_.curves) options.curveRoots.push_back(curveRoot(g));
    RegionsKey key{r_.head, options.count, options.membersPerWisp, options.seed, options.curveRoots};
    auto ok = refresh(Stage::Regions, c_.regions, std::move(key), [&]() -> Expected<Ptr<WispRegions>> {
      try {
        return std::make_shared<const WispRegions>(partitionScalp(*r_.head, options));
      } catch (const InvalidInput& e) {
        return makeError(ErrorCode::BadParameter, e.what());
      }
    });
    r_.regions = c_.regions.value;
    return ok;
  }

  Expected<void> masters() {
    MastersKey key{r_.field, r_.samples, r_.regions, r_.curves, doc_.growth, doc_.field.sampling};
    auto ok = refresh(Stage::Masters, c_.masters, std::move(key), [&] {
      return Expected<Ptr<StrandSet>>(std::make_shared<const StrandSet>(
          growWispMasters(*r_.field, *r_.samples, *r_.regions, *r_.curves, growOptionsOf(doc_), progress_)));
    });
    r_.grownMasters = c_.masters.value;
    return ok;
  }

  Expected<void> curl() {
    CurlKey key{r_.grownMasters, r_.field, r_.curves, r_.samples, r_.head};
    auto ok = refresh(Stage::Curl, c_.curl, std::move(key), [&] {
      CurlMastersOptions options;
      options.clearance = growOptionsOf(doc_).clearance;
      return Expected<Ptr<CurledMasters>>(std::make_shared<const CurledMasters>(
          curlMasters(*r_.grownMasters, *r_.field, *r_.curves, *r_.samples, r_.head->scalpCentroid(), options)));
    });
    if (!ok) return ok;
    const Ptr<CurledMasters>& curled = c_.curl.value;
    r_.curlOwner = Ptr<std::vector<std::int32_t>>(curled, &curled->owner);
    r_.curls = Ptr<std::vector<CurveCurl>>(curled, &curled->curls);
    return {};
  }

  Expected<void> members() {
    MembersKey key{c_.curl.value, r_.regions, r_.samples, r_.curves, doc_.wisps, doc_.seed};
    return refresh(Stage::Members, c_.members, std::move(key), [&] {
      const CurledMasters& curled = *c_.curl.value;
      return Expected<Ptr<StrandSet>>(std::make_shared<const StrandSet>(buildWispMembers(
          curled.masters, curled.guides, *r_.regions, *r_.samples, *r_.curves, memberOptionsOf(doc_), progress_)));
    });
  }

  Expected<void> edits() {
    EditsKey key{c_.curl.value, c_.members.value, r_.regions, r_.samples, r_.curves, r_.head, doc_.edits,
                 doc_.growth, doc_.field, doc_.wisps, doc_.seed};
    auto ok = refresh(Stage::Edits, c_.edits, std::move(key), [&] { return Expected<Ptr<EditsOutput>>(editedHair()); });
    if (!ok) return ok;
    const EditsOutput& out = *c_.edits.value;
    r_.masters = out.masters;
    r_.members = out.members;
    r_.editReports = out.reports;
    r_.edited = out.edited;
    return {};
  }

  /// The edits stage: the edit list replayed on the curled masters (§2.2); only touched wisps
  /// get new members.
  Ptr<EditsOutput> editedHair() {
    const Ptr<CurledMasters>& curled = c_.curl.value;
    auto out = std::make_shared<EditsOutput>();
    if (doc_.edits.empty()) {
      out->masters = Ptr<StrandSet>(curled, &curled->masters);
      out->members = c_.members.value;
      out->reports = std::make_shared<const std::vector<EditReport>>();
      out->edited = std::make_shared<const std::vector<bool>>(curled->masters.strandCount(), false);
      return out;
    }
    EditContext context;
    context.samples = r_.samples.get();
    context.regions = r_.regions.get();
    context.grow = growOptionsOf(doc_);
    context.field = doc_.field;
    context.upTarget = r_.head->scalpCentroid();
    context.guides = &curled->guides;
    EditedHair edited = hf::editHair(curled->masters, *c_.members.value, doc_.edits, context, *r_.curves,
                                     memberOptionsOf(doc_), progress_);
    out->masters = std::make_shared<const StrandSet>(std::move(edited.edits.masters));
    out->members = std::make_shared<const StrandSet>(std::move(edited.members));
    out->reports = std::make_shared<const std::vector<EditReport>>(std::move(edited.edits.reports));
    out->edited = std::make_shared<const std::vector<bool>>(std::move(edited.edits.touched));
    return out;
  }

  const HairstyleDocument& doc_;
  const std::filesystem::path& baseDir_;
  const PipelineOptions& options_;
  ProgressSink* progress_;
  Cache& c_;
  PipelineResult r_;
};

}  // namespace

Pipeline::Pipeline() : Pipeline(PipelineOptions{}) {}
Pipeline::Pipeline(PipelineOptions options) : options_(std::move(options)), cache_(std::make_unique<Cache>()) {}
Pipeline::~Pipeline() = default;
Pipeline::Pipeline(Pipeline&&) noexcept = default;
Pipeline& Pipeline::operator=(Pipeline&&) noexcept = default;

Expected<void> Pipeline::validate(const HairstyleDocument& document) {
  return validateDocument(document);
}

Expected<PipelineResult> Pipeline::run(const HairstyleDocument& doc, const std::filesystem::path& baseDir,
                                       ProgressSink* progress) {
  if (auto ok = validate(doc); !ok) return Unexpected{ok.error()};
  if (!cache_) cache_ = std::make_unique<Cache>();  // moved from
  // Transactional: the stages compute into a copy (of keys and shared results, cheap) that
  // replaces the cache only when the run succeeds.
  Cache next = *cache_;
  auto result = Run<Cache>(doc, baseDir, options_, progress, next).stages();
  if (result) *cache_ = std::move(next);
  return result;
}

void Pipeline::adoptHead(const HeadSpec& spec, const std::filesystem::path& baseDir,
                         std::shared_ptr<const HeadModel> head) {
  HF_ASSERT(head != nullptr, "adoptHead: a null head");
  if (!cache_) cache_ = std::make_unique<Cache>();  // moved from
  HeadKey key = headKeyOf(spec, baseDir);
  if (cache_->head.value && cache_->head.key == key) return;
  cache_->head.key = std::move(key);
  cache_->head.value = std::move(head);
}

void Pipeline::adoptSamples(std::shared_ptr<const HeadSamples> samples) {
  HF_ASSERT(samples != nullptr, "adoptSamples: null samples");
  if (!cache_) cache_ = std::make_unique<Cache>();  // moved from
  SamplesKey key{samples->headPtr(), samples->grid()};
  if (cache_->samples.value && cache_->samples.key == key) return;
  cache_->samples.key = std::move(key);
  cache_->samples.value = std::move(samples);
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

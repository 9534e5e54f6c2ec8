// SPDX-License-Identifier: GPL-3.0-or-later
// Google Benchmark targets for every stage and the whole pipeline, on the built-in head and the
// shared lps_head.obj, on a 64^3 grid. Run: build/release/bench/hf_bench (see README).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#ifdef HF_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include "hf/constraints/constraint_set.h"
#include "hf/field/laplace_field.h"
#include "hf/field/vector_field.h"
#include "hf/geometry/head_samples.h"
#include "hf/geometry/mannequin.h"
#include "hf/io/document_io.h"
#include "hf/io/samples_cache.h"
#include "hf/io/mesh_io.h"
#include "hf/pipeline.h"
#include "hf/strands/growth.h"
#include "hf/strands/members.h"
#include "hf/strands/wisp_regions.h"
#include "support/builders.h"

namespace {

using namespace hf;

constexpr int kGridNodes = 64;  // nodes along each axis: a 64^3 grid

enum HeadId { kMannequin = 0, kLps = 1 };

/// The head, its 64^3 grid samples and a four-curve hairstyle's field: built once per head,
/// as the application caches them.
struct Fixture {
  std::shared_ptr<const HeadModel> head;
  std::shared_ptr<const HeadSamples> samples;
  std::vector<CurveGeometry> curves;
  std::shared_ptr<const ConstraintSet> constraints;
  std::shared_ptr<const VectorField> field;
  HairstyleDocument doc;
};

/// 64 x 64 x 64 nodes over the cube that holds the scalp's box grown by `padding` (the
/// documents' grids follow the box instead, 58 x 53 x 64 for the same cell).
Grid grid64(const HeadModel& head, double padding) {
  const Box3 box = head.scalpBounds();
  const double longest = box.size().maxCoeff();
  Box3 cube;
  cube.min = box.center() - Eigen::Vector3d::Constant(0.5 * longest);
  cube.max = box.center() + Eigen::Vector3d::Constant(0.5 * longest);
  const Grid grid = Grid::covering(cube, (longest + 2.0 * padding) / (kGridNodes - 1) * 1.0001, padding);
  if (grid.dims != std::array<int, 3>{kGridNodes, kGridNodes, kGridNodes}) {
    std::fprintf(stderr, "hf_bench: the grid is %dx%dx%d, not 64^3\n", grid.dims[0], grid.dims[1], grid.dims[2]);
    std::exit(1);
  }
  return grid;
}

const Fixture& fixture(HeadId id) {
  static std::map<HeadId, std::unique_ptr<Fixture>> cache;
  auto& slot = cache[id];
  if (!slot) {
    slot = std::make_unique<Fixture>();
    Fixture& f = *slot;
    f.head = id == kMannequin ? test::mannequinHeadModel() : test::sharedHeadModel("lps_head.obj");
    f.doc = test::documentWith({test::fallingCurve(*f.head, 0), test::fallingCurve(*f.head, 90),
                                test::fallingCurve(*f.head, -90), test::fallingCurve(*f.head, 180, 45, 0.08)},
                               100, 100);
    f.samples = std::make_shared<const HeadSamples>(f.head, grid64(*f.head, f.doc.grid.padding));
    for (std::size_t i = 0; i < f.doc.curves.size(); ++i) {
      f.curves.push_back(buildCurveGeometry(f.doc.curves[i], i, *f.head, f.doc.field).value());
    }
    ConstraintOptions options;
    options.endMagnitude = f.doc.growth.stop;
    f.constraints = std::make_shared<const ConstraintSet>(buildConstraints(f.curves, *f.samples, options));
    f.field = std::make_shared<const VectorField>(solveField(*f.constraints, *f.samples, FieldOptions{f.doc.field.sigma}));
  }
  return *slot;
}

std::vector<std::int32_t> iota(std::size_t n) {
  std::vector<std::int32_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<std::int32_t>(i);
  return ids;
}

void headPrecompute(benchmark::State& state) {
  const auto id = static_cast<HeadId>(state.range(0));
  TriangleMesh mesh = id == kMannequin ? mannequinHead() : readMesh(test::sharedHead("lps_head.obj")).value();
  for (auto _ : state) {
    auto head = std::make_shared<const HeadModel>(HeadModel::withScalpGroupOrRule(mesh));
    HeadSamples samples(head, grid64(*head, 0.12));
    benchmark::DoNotOptimize(samples.headDistance(0));
  }
  state.counters["grid_nodes"] = static_cast<double>(grid64(*fixture(id).head, 0.12).nodeCount());
}

/// The same samples read back from the on-disk cache (`hairflow generate`'s warm runs): the read,
/// the checksum and the checks, every iteration a hit.
void samplesFromDiskCache(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<HeadId>(state.range(0)));
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("hf_bench_cache_" + std::to_string(::getpid()));
  if (cachedHeadSamples(f.head, f.samples->grid(), folder).outcome != SamplesCacheOutcome::Miss) {
    state.SkipWithError("the cache folder was not empty");
  }
  for (auto _ : state) {
    const CachedSamples hit = cachedHeadSamples(f.head, f.samples->grid(), folder);
    if (hit.outcome != SamplesCacheOutcome::Hit) state.SkipWithError("not a hit");
    benchmark::DoNotOptimize(hit.samples->headDistance(0));
  }
  std::error_code ec;
  state.counters["entry_MB"] =
      static_cast<double>(std::filesystem::file_size(samplesCacheFile(folder, *f.head, f.samples->grid()), ec)) / 1e6;
  std::filesystem::remove_all(folder, ec);
}

void curvesAndConstraints(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<HeadId>(state.range(0)));
  for (auto _ : state) {
    std::vector<CurveGeometry> curves;
    for (std::size_t i = 0; i < f.doc.curves.size(); ++i) {
      curves.push_back(buildCurveGeometry(f.doc.curves[i], i, *f.head, f.doc.field).value());
    }
    benchmark::DoNotOptimize(buildConstraints(curves, *f.samples).nodes.size());
  }
}

void fieldFill(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<HeadId>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(solveField(*f.constraints, *f.samples, FieldOptions{f.doc.field.sigma}).vectors.data());
  }
  state.counters["nodes"] = static_cast<double>(f.samples->grid().nodeCount());
  state.counters["constrained"] = static_cast<double>(f.constraints->nodes.size());
}

/// The Laplace solve (field.method "laplace") on the same constraints, warm-started from the
/// propagated field, with each preconditioner (0 multigrid, 1 incomplete Cholesky, 2 Jacobi):
/// counters give the CG iterations (multigrid: of its one solve of x, y and z interleaved, on
/// the matrix-free stencil; the others: x + y + z on the assembled matrix) and the final
/// relative residual. CPU time is the process's (every thread's).
void laplaceField(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<HeadId>(state.range(0)));
  LaplaceOptions options;
  options.preconditioner = static_cast<LaplacePreconditioner>(state.range(1));
  LaplaceStats stats;
  for (auto _ : state) {
    LaplaceField solved = solveLaplaceField(*f.field, options);
    stats = solved.stats;
    benchmark::DoNotOptimize(solved.field.vectors.data());
  }
  state.counters["unknowns"] = static_cast<double>(stats.unknowns);
  state.counters["iterations"] = stats.iterations;
  state.counters["residual"] = stats.residual;
}

#ifdef HF_HAVE_CHOLMOD
/// The same system (laplaceSystem) solved directly by CHOLMOD's supernodal Cholesky through
/// Eigen's CholmodSupport: assembly, analysis (fill-reducing ordering), factorisation and the
/// three solves, as solveLaplaceField would do them. Counters: the time of each part of the last
/// iteration, the factor's non-zeros and the largest relative residual |b - A x| / |b|.
void laplaceCholmod(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<HeadId>(state.range(0)));
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  double assemble = 0.0, analyse = 0.0, factor = 0.0, solve = 0.0, residual = 0.0, factorNonZeros = 0.0;
  LaplaceSystem system;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    system = laplaceSystem(*f.field);
    const auto t1 = Clock::now();
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
    llt.analyzePattern(system.matrix);
    const auto t2 = Clock::now();
    llt.factorize(system.matrix);
    const auto t3 = Clock::now();
    if (llt.info() != Eigen::Success) state.SkipWithError("CHOLMOD could not factor the matrix");
    const Eigen::MatrixX3d x = llt.solve(system.rhs);
    const auto t4 = Clock::now();
    benchmark::DoNotOptimize(x.data());
    assemble = seconds(t0, t1);
    analyse = seconds(t1, t2);
    factor = seconds(t2, t3);
    solve = seconds(t3, t4);
    residual = 0.0;
    for (int c = 0; c < 3; ++c) {
      residual = std::max(residual, (system.rhs.col(c) - system.matrix * x.col(c)).norm() / system.rhs.col(c).norm());
    }
    factorNonZeros = static_cast<double>(llt.cholmod().lnz);
  }
  state.counters["unknowns"] = static_cast<double>(system.nodes.size());
  state.counters["assemble_ms"] = 1e3 * assemble;
  state.counters["analyse_ms"] = 1e3 * analyse;
  state.counters["factor_ms"] = 1e3 * factor;
  state.counters["solve_ms"] = 1e3 * solve;
  state.counters["factor_nnz"] = factorNonZeros;
  state.counters["residual"] = residual;
}
#endif

void regions(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<HeadId>(state.range(0)));
  RegionOptions options;
  options.count = static_cast<int>(state.range(1));
  options.membersPerWisp = 99;
  for (auto _ : state) benchmark::DoNotOptimize(partitionScalp(*f.head, options).memberRoots.size());
}

void masters(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<HeadId>(state.range(0)));
  RegionOptions options;
  options.count = static_cast<int>(state.range(1));
  options.membersPerWisp = 0;
  const WispRegions r = partitionScalp(*f.head, options);
  const auto ids = iota(r.centres.size());
  std::size_t nodes = 0;
  for (auto _ : state) {
    const StrandSet m = growMasters(*f.field, *f.samples, r.centres, ids, growOptionsOf(f.doc));
    nodes = m.pointCount();
    benchmark::DoNotOptimize(m.points.data());
  }
  state.counters["nodes"] = static_cast<double>(nodes);
}

void members(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<HeadId>(state.range(0)));
  RegionOptions options;
  options.count = static_cast<int>(state.range(1));
  options.membersPerWisp = 99;
  const WispRegions r = partitionScalp(*f.head, options);
  const StrandSet m = growMasters(*f.field, *f.samples, r.centres, iota(r.centres.size()), growOptionsOf(f.doc));
  std::size_t nodes = 0, bytes = 0;
  for (auto _ : state) {
    const StrandSet s = buildMembers(m, r, *f.samples, memberOptionsOf(f.doc));
    nodes = s.pointCount();
    bytes = s.memoryBytes();
    benchmark::DoNotOptimize(s.points.data());
  }
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["bytes_per_node"] = static_cast<double>(bytes) / static_cast<double>(nodes);
}

/// Masters and members together: "K x N strands".
void strands(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<HeadId>(state.range(0)));
  RegionOptions options;
  options.count = static_cast<int>(state.range(1));
  options.membersPerWisp = 99;
  const WispRegions r = partitionScalp(*f.head, options);
  const auto ids = iota(r.centres.size());
  std::size_t nodes = 0, bytes = 0;
  for (auto _ : state) {
    const StrandSet m = growMasters(*f.field, *f.samples, r.centres, ids, growOptionsOf(f.doc));
    const StrandSet s = buildMembers(m, r, *f.samples, memberOptionsOf(f.doc));
    nodes = m.pointCount() + s.pointCount();
    bytes = m.memoryBytes() + s.memoryBytes();
    benchmark::DoNotOptimize(s.points.data());
  }
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["bytes_per_node"] = static_cast<double>(bytes) / static_cast<double>(nodes);
}

/// Everything after the cached head precomputation: curves, constraints, field, regions,
/// masters, members.
void pipeline(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<HeadId>(state.range(0)));
  RegionOptions options;
  options.count = static_cast<int>(state.range(1));
  options.membersPerWisp = 99;
  ConstraintOptions constraintOptions;
  constraintOptions.endMagnitude = f.doc.growth.stop;
  for (auto _ : state) {
    std::vector<CurveGeometry> curves;
    for (std::size_t i = 0; i < f.doc.curves.size(); ++i) {
      curves.push_back(buildCurveGeometry(f.doc.curves[i], i, *f.head, f.doc.field).value());
    }
    const ConstraintSet c = buildConstraints(curves, *f.samples, constraintOptions);
    const VectorField field = solveField(c, *f.samples, FieldOptions{f.doc.field.sigma});
    const WispRegions r = partitionScalp(*f.head, options);
    const StrandSet m = growMasters(field, *f.samples, r.centres, iota(r.centres.size()), growOptionsOf(f.doc));
    const StrandSet s = buildMembers(m, r, *f.samples, memberOptionsOf(f.doc));
    benchmark::DoNotOptimize(s.points.data());
  }
}

/// One wisp edit on a cached 100 x 100 hairstyle: the pipeline re-runs only the edit stage
/// (edited masters, the touched wisps' members, the splice). Alternates two drags so every
/// iteration recomputes.
void editUpdate(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<HeadId>(state.range(0)));
  HairstyleDocument doc = f.doc;
  doc.head.mesh = state.range(0) == kMannequin ? "" : test::sharedHead("lps_head.obj").string();
  doc.grid.cell = f.samples->grid().cell;
  Pipeline pipeline;
  if (!pipeline.run(doc, ".")) state.SkipWithError("pipeline failed");
  WispEdit drag;
  drag.type = static_cast<EditType>(state.range(1));
  drag.wisps = {10, 11, 12};
  drag.node = 8;
  drag.translation = Eigen::Vector3d(0.01, 0.0, 0.0);
  if (drag.type == EditType::Cut) {
    drag.stroke.camera.position = Eigen::Vector3d(1.0, 0.2, 0.0);
    drag.stroke.camera.focalPoint = Eigen::Vector3d(0.0, 0.2, 0.0);
    drag.stroke.points = {{0, 300}, {800, 300}};
  }
  int flip = 0;
  for (auto _ : state) {
    drag.translation.x() = (flip++ % 2) ? 0.01 : 0.012;
    if (drag.type == EditType::Cut) drag.stroke.points[1].y() = (flip % 2) ? 300 : 301;
    doc.edits = {drag};
    const auto r = pipeline.run(doc, ".");
    if (!r || !r->editReports->front().applied) {
      state.SkipWithError("the edit did not apply");
      break;
    }
    benchmark::DoNotOptimize(r->members->points.data());
  }
}

/// The update after one sketched stroke on an example document (data/styles, 100 x 100 on the
/// built-in head, head and regions cached as in the application): curves, constraints, field,
/// masters and members. Alternates two versions of the last curve so every iteration
/// recomputes.
void strokeUpdate(benchmark::State& state) {
  static const char* const kStyles[] = {"fig10_straight.json", "fig11_ponytail.json", "fig12_curly.json"};
  auto doc = readDocument(test::dataPath(std::string("styles/") + kStyles[state.range(0)]));
  if (!doc) {
    state.SkipWithError(doc.error().message.c_str());
    return;
  }
  Pipeline pipeline;
  if (!pipeline.run(*doc, ".")) state.SkipWithError("pipeline failed");
  HairstyleDocument other = *doc;
  other.curves.back().points.back().x() += 0.002;
  int flip = 0;
  for (auto _ : state) {
    const auto r = pipeline.run((flip++ % 2) ? other : *doc, ".");
    benchmark::DoNotOptimize(r->members->points.data());
  }
}

/// The heads to measure: the built-in one always, lps_head.obj when the shared heads are there
/// (said once on stderr otherwise).
std::vector<int> heads() {
  static const std::vector<int> ids = [] {
    const std::string missing = test::sharedHeadsMissing();
    if (missing.empty()) return std::vector<int>{kMannequin, kLps};
    std::fprintf(stderr, "hf_bench: skipping the lps_head benchmarks: %s\n", missing.c_str());
    return std::vector<int>{kMannequin};
  }();
  return ids;
}
void headArgs(benchmark::internal::Benchmark* b) {
  b->ArgNames({"head"});
  for (const int head : heads()) b->Arg(head);
}
void sizeArgs(benchmark::internal::Benchmark* b) {
  b->ArgNames({"head", "wisps"});
  for (const int head : heads()) {
    for (const int wisps : {100, 1000}) b->Args({head, wisps});
  }
}

BENCHMARK(headPrecompute)->Apply(headArgs)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(samplesFromDiskCache)->Apply(headArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(curvesAndConstraints)->Apply(headArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(fieldFill)->Apply(headArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(laplaceField)
    ->Apply([](benchmark::internal::Benchmark* b) {
      b->ArgNames({"head", "preconditioner"});
      for (const int head : heads()) {
        for (const int pc : {0, 1, 2}) b->Args({head, pc});
      }
    })
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);
#ifdef HF_HAVE_CHOLMOD
BENCHMARK(laplaceCholmod)
    ->Apply([](benchmark::internal::Benchmark* b) {
      b->ArgNames({"head"});
      for (const int head : heads()) b->Args({head});
    })
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);
#endif
BENCHMARK(regions)->Apply(sizeArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(masters)->Apply(sizeArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(members)->Apply(sizeArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(strands)->Apply(sizeArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(pipeline)->Apply(sizeArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(strokeUpdate)->ArgNames({"style"})->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(editUpdate)
    ->ArgNames({"head", "edit"})
    ->Args({kMannequin, static_cast<int>(EditType::Drag)})
    ->Args({kMannequin, static_cast<int>(EditType::Cut)})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

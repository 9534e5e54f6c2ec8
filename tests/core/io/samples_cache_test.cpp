// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/samples_cache.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "hf/pipeline.h"
#include "support/builders.h"
#include "support/temp_dir.h"

namespace hf {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

Grid gridFor(const HeadModel& head, double cell = 0.01) {
  return Grid::covering(head.scalpBounds(), cell, 0.03);
}

std::string fileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The samples answer the same exact and interpolated queries at random points near the head.
void expectSameQueries(const HeadSamples& a, const HeadSamples& b) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.13, 0.13);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(u(rng), 0.2 + u(rng), u(rng));
    EXPECT_EQ(a.distance(p), b.distance(p));
    EXPECT_EQ(a.sampleNearSurface(p).signedDistance, b.sampleNearSurface(p).signedDistance);
    EXPECT_EQ(a.pushOut(p, 0.002), b.pushOut(p, 0.002));
  }
}

TEST(SamplesCache, SecondRequestIsAHitWithIdenticalSamples) {
  const TempDir dir;
  const auto head = test::sphereHead();
  const Grid grid = gridFor(*head);
  const CachedSamples first = cachedHeadSamples(head, grid, dir.path());
  EXPECT_EQ(first.outcome, SamplesCacheOutcome::Miss);
  EXPECT_TRUE(fs::is_regular_file(samplesCacheFile(dir.path(), *head, grid)));
  const CachedSamples second = cachedHeadSamples(head, grid, dir.path());
  EXPECT_EQ(second.outcome, SamplesCacheOutcome::Hit);
  EXPECT_EQ(first.samples->toBytes(), second.samples->toBytes());
  expectSameQueries(*first.samples, *second.samples);
}

TEST(SamplesCache, EmptyFolderTurnsTheCacheOff) {
  const auto head = test::sphereHead();
  const CachedSamples s = cachedHeadSamples(head, gridFor(*head), fs::path());
  EXPECT_EQ(s.outcome, SamplesCacheOutcome::Off);
  ASSERT_TRUE(s.samples);
}

TEST(SamplesCache, CorruptTruncatedOrForeignEntriesAreRebuiltNeverTrusted) {
  const TempDir dir;
  const auto head = test::sphereHead();
  const Grid grid = gridFor(*head);
  const HeadSamples fresh(head, grid);
  const fs::path file = samplesCacheFile(dir.path(), *head, grid);
  ASSERT_EQ(cachedHeadSamples(head, grid, dir.path()).outcome, SamplesCacheOutcome::Miss);
  const std::string good = fileBytes(file);

  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
  std::string foreign = good;  // a valid-looking entry stored under another key
  foreign[16] = static_cast<char>(foreign[16] ^ 1);
  for (const std::string& bad : {flipped, good.substr(0, good.size() / 3), std::string("HFSAMPLE"),
                                 std::string(), foreign}) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bad;
    const CachedSamples s = cachedHeadSamples(head, grid, dir.path());
    EXPECT_EQ(s.outcome, SamplesCacheOutcome::Rebuilt) << bad.size() << " bytes";
    EXPECT_EQ(s.samples->toBytes(), fresh.toBytes());
    EXPECT_EQ(fileBytes(file), good);  // the bad entry was overwritten with a good one
  }
}

TEST(SamplesCache, KeyFollowsMeshScalpAndGrid) {
  const auto head = test::sphereHead();
  const Grid grid = gridFor(*head);
  const std::uint64_t key = samplesCacheKey(*head, grid);
  EXPECT_EQ(samplesCacheKey(*test::sphereHead(), grid), key);  // same content, same key
  EXPECT_NE(samplesCacheKey(*head, gridFor(*head, 0.011)), key);
  Grid moved = grid;
  moved.origin.x() += 1e-9;
  EXPECT_NE(samplesCacheKey(*head, moved), key);
  TriangleMesh mesh = head->mesh();
  mesh.vertices[3].y() += 1e-9;
  EXPECT_NE(samplesCacheKey(HeadModel(mesh, head->scalpFaces()), grid), key);
  std::vector<std::int32_t> scalp = head->scalpFaces();
  scalp.pop_back();
  EXPECT_NE(samplesCacheKey(HeadModel(head->mesh(), scalp), grid), key);
}

TEST(SamplesCache, AFolderThatCannotBeWrittenStillGivesSamples) {
  const TempDir dir;
  const fs::path notAFolder = dir.file("plain-file", "x");
  const auto head = test::sphereHead();
  const CachedSamples s = cachedHeadSamples(head, gridFor(*head), notAFolder / "cache");
  EXPECT_EQ(s.outcome, SamplesCacheOutcome::Miss);
  ASSERT_TRUE(s.samples);
  EXPECT_EQ(s.samples->toBytes(), HeadSamples(head, gridFor(*head)).toBytes());
}

TEST(SamplesCache, PipelineWithTheCacheGrowsTheSameHair) {
  const TempDir dir;
  const auto head = test::mannequinHeadModel();
  const HairstyleDocument doc =
      test::documentWith({test::fallingCurve(*head, 0), test::fallingCurve(*head, 90)}, 20, 10);
  const auto plain = Pipeline().run(doc, ".");
  ASSERT_TRUE(plain.has_value()) << plain.error().message;
  EXPECT_EQ(plain->samplesCache, SamplesCacheOutcome::Off);
  for (const auto expected : {SamplesCacheOutcome::Miss, SamplesCacheOutcome::Hit}) {
    Pipeline cached(PipelineOptions{dir.path()});
    const auto r = cached.run(doc, ".");
    ASSERT_TRUE(r.has_value()) << r.error().message;
    EXPECT_EQ(r->samplesCache, expected);
    const StrandSet a = plain->allStrands(), b = r->allStrands();
    EXPECT_EQ(a.points, b.points);
    EXPECT_EQ(a.offsets, b.offsets);
  }
}

}  // namespace
}  // namespace hf

// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/strand_import.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "hf/io/strand_export.h"
#include "support/temp_dir.h"

namespace hf {
namespace {

static_assert(std::endian::native == std::endian::little, "the byte builders below assume it");

/// Every format stores single precision: a coordinate reads back as its float, to this.
constexpr double kFloatTolerance = 1e-7;

// === Builders

/// Four strands: 3 nodes (master, wisp 0), 1 node (left out by every writer), 4 nodes (wisp 1,
/// collision), 2 nodes (wisp 7, cut).
StrandSet sampleStrands() {
  StrandSet strands;
  strands.add({{0.0, 0.3, 0.0}, {0.001, 0.295, 0.01}, {0.002, 0.29, 0.02}}, 0, true,
              StopReason::WeakField);
  strands.add({{-0.05, 0.28, 0.01}}, 1, false, StopReason::MaxNodes);
  strands.add({{0.1, 0.25, -0.1}, {0.1, 0.2, -0.11}, {0.1, 0.15, -0.125}, {0.1 / 3.0, 0.1, -0.13}},
              1, false, StopReason::Collision);
  strands.add({{-0.2, 1e-6, 0.3}, {-0.21, -0.05, 0.31}}, 7, false, StopReason::Cut);
  return strands;
}

/// `strands` without the strands the writers leave out (fewer than 2 nodes).
StrandSet written(const StrandSet& strands) {
  StrandSet out;
  for (std::size_t i = 0; i < strands.strandCount(); ++i) {
    if (strands.size(i) < 2) continue;
    out.add({strands.begin(i), strands.begin(i) + strands.size(i)}, strands.wisp[i],
            strands.master[i] != 0, strands.stop[i]);
  }
  return out;
}

/// Checks `read` against `expected` point by point (to float precision), and the per-strand
/// values when the format carries them (otherwise the documented defaults).
void expectStrands(const StrandSet& read, const StrandSet& expected, bool carriesTags) {
  ASSERT_EQ(read.strandCount(), expected.strandCount());
  ASSERT_EQ(read.pointCount(), expected.pointCount());
  EXPECT_EQ(read.offsets, expected.offsets);
  for (std::size_t k = 0; k < read.pointCount(); ++k) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(read.points[k][a], static_cast<float>(expected.points[k][a]), kFloatTolerance)
          << "point " << k;
    }
  }
  for (std::size_t i = 0; i < read.strandCount(); ++i) {
    EXPECT_EQ(read.wisp[i], carriesTags ? expected.wisp[i] : -1);
    EXPECT_EQ(read.master[i], carriesTags ? expected.master[i] : 0);
    EXPECT_EQ(read.stop[i], carriesTags ? expected.stop[i] : StopReason::WeakField);
  }
}

/// The error message of a parse that must fail.
std::string errorOf(const std::string& bytes, ExportFormat format, const std::string& name) {
  const auto read = parseStrandImport(bytes, format, name);
  if (read) return "(parsed " + std::to_string(read->strands.strandCount()) + " strands)";
  return read.error().message;
}

template <class T>
void appendRaw(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

/// A .hair header: the counts and flags given, defaults, an empty info string.
std::string hairHeader(std::uint32_t hairs, std::uint32_t points, std::uint32_t flags,
                       std::uint32_t defaultSegments = 0) {
  std::string out = "HAIR";
  appendRaw(out, hairs);
  appendRaw(out, points);
  appendRaw(out, flags);
  appendRaw(out, defaultSegments);
  appendRaw(out, 0.001F);
  appendRaw(out, 0.0F);
  for (int c = 0; c < 3; ++c) appendRaw(out, 0.5F);
  out.resize(128, '\0');
  return out;
}

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t triple = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size())
      triple |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) triple |= static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(triple >> 18) & 63U];
    out += kAlphabet[(triple >> 12) & 63U];
    out += i + 1 < bytes.size() ? kAlphabet[(triple >> 6) & 63U] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[triple & 63U] : '=';
  }
  return out;
}

/// A hand-written ascii .vtp: two lines (3 and 2 points) and a one-point line, Float64 points,
/// Int32 cells, no CellData.
std::string asciiVtp() {
  return R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
  <PolyData>
    <Piece NumberOfPoints="6" NumberOfVerts="0" NumberOfLines="3" NumberOfStrips="0" NumberOfPolys="0">
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">
          0 0 0  0 0.5 0  0 1 0
          1 0 0  1 -0.25 1e-3
          9 9 9
        </DataArray>
      </Points>
      <Lines>
        <DataArray type="Int32" Name="connectivity" format="ascii">0 1 2 3 4 5</DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">3 5 6</DataArray>
      </Lines>
    </Piece>
  </PolyData>
</VTKFile>
)";
}

/// Written by VTK 9.1's vtkXMLPolyDataWriter (binary, uncompressed): two polylines of 3 and 2
/// points, a cell array `wisp` (4, -2), empty Verts, Strips and Polys, and the <InformationKey>
/// VTK nests inside the Points DataArray after its values (it does so in ascii files too).
std::string vtkWrittenVtp() {
  return R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian" header_type="UInt32">
  <PolyData>
    <Piece NumberOfPoints="5" NumberOfVerts="0" NumberOfLines="2" NumberOfStrips="0" NumberOfPolys="0">
      <PointData>
      </PointData>
      <CellData>
        <DataArray type="Int32" Name="wisp" format="binary" RangeMin="-2" RangeMax="4">
          CAAAAAQAAAD+////
        </DataArray>
      </CellData>
      <Points>
        <DataArray type="Float32" Name="Points" NumberOfComponents="3" format="binary" RangeMin="0" RangeMax="1.030776891475597">
          PAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA/AAAAAAAAAAAAAIA/AACAPgAAgD8AAAAAAAAAAAAAgD8AAIC+bxKDOg==
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">
              0
            </Value>
            <Value index="1">
              1.0307768915
            </Value>
          </InformationKey>
        </DataArray>
      </Points>
      <Verts>
        <DataArray type="Int64" Name="connectivity" format="binary" RangeMin="1e+299" RangeMax="-1e+299">
          AAAAAA==
        </DataArray>
        <DataArray type="Int64" Name="offsets" format="binary" RangeMin="1e+299" RangeMax="-1e+299">
          AAAAAA==
        </DataArray>
      </Verts>
      <Lines>
        <DataArray type="Int64" Name="connectivity" format="binary" RangeMin="0" RangeMax="4">
          KAAAAAAAAAAAAAAAAQAAAAAAAAACAAAAAAAAAAMAAAAAAAAABAAAAAAAAAA=
        </DataArray>
        <DataArray type="Int64" Name="offsets" format="binary" RangeMin="3" RangeMax="5">
          EAAAAAMAAAAAAAAABQAAAAAAAAA=
        </DataArray>
      </Lines>
      <Strips>
        <DataArray type="Int64" Name="connectivity" format="binary" RangeMin="1e+299" RangeMax="-1e+299">
          AAAAAA==
        </DataArray>
        <DataArray type="Int64" Name="offsets" format="binary" RangeMin="1e+299" RangeMax="-1e+299">
          AAAAAA==
        </DataArray>
      </Strips>
      <Polys>
        <DataArray type="Int64" Name="connectivity" format="binary" RangeMin="1e+299" RangeMax="-1e+299">
          AAAAAA==
        </DataArray>
        <DataArray type="Int64" Name="offsets" format="binary" RangeMin="1e+299" RangeMax="-1e+299">
          AAAAAA==
        </DataArray>
      </Polys>
    </Piece>
  </PolyData>
</VTKFile>
)";
}

// === Round trips through our own writers

TEST(StrandImport, VtpRoundTripKeepsPointsAndPerStrandValues) {
  const StrandSet strands = sampleStrands();
  const auto read = parseStrandImport(formatVtp(strands), ExportFormat::Vtp, "s.vtp");
  ASSERT_TRUE(read) << read.error().message;
  expectStrands(read->strands, written(strands), true);
  EXPECT_EQ(read->skipped, 0U);
}

TEST(StrandImport, ObjRoundTripPerStrandAndPerSegment) {
  const StrandSet strands = sampleStrands();
  for (const bool segments : {false, true}) {
    SCOPED_TRACE(segments ? "--obj-segments" : "one l per strand");
    const auto read =
        parseStrandImport(formatObj(strands, ObjOptions{segments}), ExportFormat::Obj, "s.obj");
    ASSERT_TRUE(read) << read.error().message;
    expectStrands(read->strands, written(strands), false);
  }
}

TEST(StrandImport, HairRoundTrip) {
  const StrandSet strands = sampleStrands();
  const auto read = parseStrandImport(formatHair(strands), ExportFormat::Hair, "s.hair");
  ASSERT_TRUE(read) << read.error().message;
  expectStrands(read->strands, written(strands), false);
}

TEST(StrandImport, UsdaRoundTripKeepsPointsAndPrimvars) {
  const StrandSet strands = sampleStrands();
  const auto read = parseStrandImport(formatUsda(strands), ExportFormat::Usda, "s.usda");
  ASSERT_TRUE(read) << read.error().message;
  expectStrands(read->strands, written(strands), true);
}

TEST(StrandImport, EmptyStrandSetsRoundTripInEveryFormat) {
  const StrandSet empty;
  const std::vector<std::pair<ExportFormat, std::string>> files = {
      {ExportFormat::Vtp, formatVtp(empty)},
      {ExportFormat::Obj, formatObj(empty)},
      {ExportFormat::Hair, formatHair(empty)},
      {ExportFormat::Usda, formatUsda(empty)},
      {ExportFormat::Vtp,
       "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"0\" NumberOfLines=\"0\">"
       "<Lines/></Piece></PolyData></VTKFile>"}};
  for (const auto& [format, bytes] : files) {
    const auto read = parseStrandImport(bytes, format, "empty");
    ASSERT_TRUE(read) << read.error().message;
    EXPECT_EQ(read->strands.strandCount(), 0U);
    EXPECT_EQ(read->strands.pointCount(), 0U);
  }
}

TEST(StrandImport, ReadStrandsReadsEveryWrittenFileByItsExtension) {
  const test::TempDir dir;
  const StrandSet strands = sampleStrands();
  for (const char* file : {"s.vtp", "s.obj", "s.hair", "s.usda", "S.USDA"}) {
    const auto path = dir.path() / file;
    ASSERT_TRUE(writeStrands(strands, path));
    const auto read = readStrands(path);
    ASSERT_TRUE(read) << read.error().message;
    const auto format = importFormatFor(path);
    ASSERT_TRUE(format);
    expectStrands(*read, written(strands),
                  *format == ExportFormat::Vtp || *format == ExportFormat::Usda);
  }
}

// === Hand-written files

TEST(StrandImport, AsciiVtpWithoutCellDataGivesDefaultsAndSkipsOnePointLines) {
  const auto read = parseStrandImport(asciiVtp(), ExportFormat::Vtp, "a.vtp");
  ASSERT_TRUE(read) << read.error().message;
  const StrandSet& s = read->strands;
  ASSERT_EQ(s.strandCount(), 2U);
  EXPECT_EQ(read->skipped, 1U);
  EXPECT_EQ(s.offsets, (std::vector<std::uint32_t>{0, 3, 5}));
  EXPECT_NEAR(s.points[1].y(), 0.5, kFloatTolerance);
  EXPECT_NEAR(s.points[4].z(), 1e-3, kFloatTolerance);
  EXPECT_EQ(s.wisp, (std::vector<std::int32_t>{-1, -1}));
  EXPECT_EQ(s.stop[1], StopReason::WeakField);
}

TEST(StrandImport, BinaryVtpWithUInt32HeadersEncodedApartFromTheirData) {
  // VTK's own writer may encode each array's header as its own base64 block (padding inside
  // the stream); UInt32 headers are VTK's default.
  auto block = [](const std::string& raw) {
    std::string header;
    appendRaw(header, static_cast<std::uint32_t>(raw.size()));
    return base64(header) + base64(raw);
  };
  std::string points;
  for (const float v : {0.F, 0.F, 0.F, 0.F, 1.F, 0.F, 2.F, 0.F, 0.F, 2.F, 1.5F, 0.F})
    appendRaw(points, v);
  std::string connectivity;
  std::string offsets;
  for (const std::int64_t i : {0, 1, 2, 3}) appendRaw(connectivity, i);
  for (const std::int64_t i : {2, 4}) appendRaw(offsets, i);
  std::string stop;
  for (const int v : {3, 5}) appendRaw(stop, static_cast<std::uint8_t>(v));
  const std::string vtp =
      "<VTKFile type=\"PolyData\" byte_order=\"LittleEndian\" header_type=\"UInt32\"><PolyData>\n"
      "<Piece NumberOfPoints=\"4\" NumberOfLines=\"2\"><CellData>\n"
      "<DataArray type=\"UInt8\" Name=\"stop\" format=\"binary\">" +
      block(stop) +
      "</DataArray>\n"
      "</CellData><Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" "
      "format=\"binary\">\n" +
      block(points) +
      "\n</DataArray></Points><Lines>\n"
      "<DataArray type=\"Int64\" Name=\"offsets\" format=\"binary\">" +
      block(offsets) +
      "</DataArray><DataArray type=\"Int64\" Name=\"connectivity\" format=\"binary\">" +
      block(connectivity) + "</DataArray></Lines></Piece></PolyData></VTKFile>\n";
  const auto read = parseStrandImport(vtp, ExportFormat::Vtp, "b.vtp");
  ASSERT_TRUE(read) << read.error().message;
  ASSERT_EQ(read->strands.strandCount(), 2U);
  EXPECT_NEAR(read->strands.points[3].y(), 1.5, kFloatTolerance);
  EXPECT_EQ(read->strands.stop, (std::vector<StopReason>{StopReason::Collision, StopReason::Cut}));
  EXPECT_EQ(read->strands.wisp, (std::vector<std::int32_t>{-1, -1}));
}

TEST(StrandImport, VtpWrittenByVtkParses) {
  const auto read = parseStrandImport(vtkWrittenVtp(), ExportFormat::Vtp, "vtk.vtp");
  ASSERT_TRUE(read) << read.error().message;
  const StrandSet& s = read->strands;
  EXPECT_EQ(s.offsets, (std::vector<std::uint32_t>{0, 3, 5}));
  EXPECT_EQ(s.wisp, (std::vector<std::int32_t>{4, -2}));
  EXPECT_NEAR(s.points[2].z(), 0.25, kFloatTolerance);
  EXPECT_NEAR(s.points[4].z(), 0.001, kFloatTolerance);
}

TEST(StrandImport, ObjWithNegativeIndicesFacesAndOtherRecords) {
  const std::string obj =
      "# a head and two strands\r\n"
      "o head\ng scalp\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf 1 2 3\n"
      "v 0 0.1 0\nv 0 0.2 0 # root then tip\nv 0 0.3 0.01\n"
      "l -3 -2 -1\n"
      "v 5 5 5\nv 6 6 6\n"
      "l 7/1 8/1\n"
      "l 8\n"  // one point: skipped
      "usemtl hair\ns off\n";
  const auto read = parseStrandImport(obj, ExportFormat::Obj, "h.obj");
  ASSERT_TRUE(read) << read.error().message;
  const StrandSet& s = read->strands;
  ASSERT_EQ(s.strandCount(), 2U);
  EXPECT_EQ(read->skipped, 1U);
  EXPECT_EQ(s.offsets, (std::vector<std::uint32_t>{0, 3, 5}));
  EXPECT_NEAR(s.points[0].y(), 0.1, kFloatTolerance);
  EXPECT_NEAR(s.points[2].z(), 0.01, kFloatTolerance);
  EXPECT_NEAR(s.points[4].x(), 6.0, kFloatTolerance);
}

TEST(StrandImport, ObjSegmentsChainOnlyWhereOneEndsAndTheNextStarts) {
  const std::string obj =
      "v 0 0 0\nv 0 1 0\nv 0 2 0\nv 1 0 0\nv 1 1 0\n"
      "l 1 2\nl 2 3\nl 4 5\nl 5 1\nl 1 2 3\n";
  const auto read = parseStrandImport(obj, ExportFormat::Obj, "c.obj");
  ASSERT_TRUE(read) << read.error().message;
  // 1-2-3, then 4-5-1 (chained), then the 3-index record on its own.
  EXPECT_EQ(read->strands.offsets, (std::vector<std::uint32_t>{0, 3, 6, 9}));
}

TEST(StrandImport, HairWithoutSegmentsArrayUsesTheDefaultCount) {
  // Two hairs of the default 2 segments, with a thickness array to skip past the points.
  std::string hair = hairHeader(2, 6, (1U << 1) | (1U << 2), 2);
  for (int k = 0; k < 18; ++k) appendRaw(hair, static_cast<float>(k) * 0.01F);
  for (int k = 0; k < 6; ++k) appendRaw(hair, 0.5F);
  const auto read = parseStrandImport(hair, ExportFormat::Hair, "d.hair");
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read->strands.offsets, (std::vector<std::uint32_t>{0, 3, 6}));
  EXPECT_NEAR(read->strands.points[5].z(), 0.17, kFloatTolerance);
}

TEST(StrandImport, HairOfZeroSegmentsIsSkippedAndCounted) {
  std::string hair = hairHeader(3, 5, 3);
  for (const int segments : {1, 0, 1}) appendRaw(hair, static_cast<std::uint16_t>(segments));
  for (int k = 0; k < 15; ++k) appendRaw(hair, static_cast<float>(k));
  const auto read = parseStrandImport(hair, ExportFormat::Hair, "z.hair");
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read->skipped, 1U);
  EXPECT_EQ(read->strands.offsets, (std::vector<std::uint32_t>{0, 2, 4}));
  EXPECT_NEAR(read->strands.points[2].x(), 9.0, kFloatTolerance);  // point 3 of the file
}

TEST(StrandImport, UsdaWithTwoPrimsOtherWhitespaceAndCentimetres) {
  const std::string usda = R"(#usda 1.0
(
    metersPerUnit = 0.01
    upAxis = "Y"
    doc = """a { brace in a string
and def BasisCurves "NotAPrim" in a comment"""
)

def Xform "Groom"
{
    def BasisCurves "Front" (
        prepend apiSchemas = ["MaterialBindingAPI"]
    )
    {
        uniform token type = "linear"
        int[] curveVertexCounts = [2,3]
        point3f[] points = [(0,0,0),(0, 10, 0),
            (100, 0, 0) , ( 100 , 10 , 0 ),
            (100, 20, 5)]   # a comment with } in it
        float[] widths = [0.01] (interpolation = "constant")
    }
    def BasisCurves "Back"
    {
        uniform token type="linear"
        int[] curveVertexCounts=[ 1 , 2 ]
        point3f[] points=[(1,1,1),(2,2,2),(3,3,3)]
        int[] primvars:wisp = [4, 5] (interpolation = "uniform")
    }
}
)";
  const auto read = parseStrandImport(usda, ExportFormat::Usda, "g.usda");
  ASSERT_TRUE(read) << read.error().message;
  const StrandSet& s = read->strands;
  ASSERT_EQ(s.strandCount(), 3U);
  EXPECT_EQ(read->skipped, 1U);
  EXPECT_EQ(s.offsets, (std::vector<std::uint32_t>{0, 2, 5, 7}));
  EXPECT_NEAR(s.points[1].y(), 0.1, kFloatTolerance);
  EXPECT_NEAR(s.points[4].z(), 0.05, kFloatTolerance);
  EXPECT_NEAR(s.points[6].x(), 0.03, kFloatTolerance);
  EXPECT_EQ(s.wisp, (std::vector<std::int32_t>{-1, -1, 5}));
}

TEST(StrandImport, UsdaWrittenByUsdCoreParses) {
  // Written by usd-core 26.11 (pxr.UsdGeom.BasisCurves, metersPerUnit 0.01): attribute order,
  // blank lines and metadata blocks as pxr writes them.
  const std::string usda = R"(#usda 1.0
(
    metersPerUnit = 0.01
    upAxis = "Y"
)

def Xform "Groom"
{
    def BasisCurves "Front"
    {
        int[] curveVertexCounts = [3, 2]
        point3f[] points = [(0, 0, 0), (0, 10, 0), (0, 20, 1.5), (5, 0, 0), (5, -10, 0.25)]
        int[] primvars:wisp = [3, 4] (
            interpolation = "uniform"
        )
        uniform token type = "linear"
        float[] widths = [0.1]
    }

    def BasisCurves "Back"
    {
        int[] curveVertexCounts = [2]
        point3f[] points = [(0.001, 2500000, -7), (1, 2, 3)]
        uniform token type = "linear"
    }
}

)";
  const auto read = parseStrandImport(usda, ExportFormat::Usda, "pxr.usda");
  ASSERT_TRUE(read) << read.error().message;
  const StrandSet& s = read->strands;
  EXPECT_EQ(s.offsets, (std::vector<std::uint32_t>{0, 3, 5, 7}));
  EXPECT_EQ(s.wisp, (std::vector<std::int32_t>{3, 4, -1}));
  EXPECT_NEAR(s.points[2].z(), 0.015, kFloatTolerance);
  EXPECT_NEAR(s.points[4].y(), -0.1, kFloatTolerance);
  EXPECT_NEAR(s.points[5].y(), 25000.0, kFloatTolerance);
  EXPECT_NEAR(s.points[5].x(), 1e-5, kFloatTolerance);
}

// === Refusals, each in one exact line

TEST(StrandImport, MalformedHairFilesAreRefusedInOneLine) {
  EXPECT_EQ(errorOf("HAIR", ExportFormat::Hair, "x.hair"),
            "x.hair: 4 bytes, shorter than the 128-byte .hair header");
  EXPECT_EQ(errorOf(std::string(128, 'A'), ExportFormat::Hair, "x.hair"),
            "x.hair: not a .hair file (it does not start with HAIR)");
  std::string three = hairHeader(1, 10000, 3);
  appendRaw(three, std::uint16_t{9999});
  for (int k = 0; k < 9; ++k) appendRaw(three, 1.0F);
  EXPECT_EQ(errorOf(three, ExportFormat::Hair, "x.hair"),
            "x.hair: header says 10000 points but the file holds 3");
  EXPECT_EQ(errorOf(hairHeader(0xFFFFFFFFU, 0xFFFFFFFFU, 3), ExportFormat::Hair, "x.hair"),
            "x.hair: header says 4294967295 hairs but the file holds 0 segment counts");
  EXPECT_EQ(errorOf(hairHeader(0xFFFFFFFFU, 0xFFFFFFFFU, 2, 7), ExportFormat::Hair, "x.hair"),
            "x.hair: header says 4294967295 points but the file holds 0");
  EXPECT_EQ(errorOf(hairHeader(1, 2, 1), ExportFormat::Hair, "x.hair"),
            "x.hair: the header announces no points array (bit 1 of its flags is clear)");
  std::string sum = hairHeader(2, 3, 3);
  for (const int segments : {1, 1}) appendRaw(sum, static_cast<std::uint16_t>(segments));
  for (int k = 0; k < 9; ++k) appendRaw(sum, 1.0F);
  EXPECT_EQ(errorOf(sum, ExportFormat::Hair, "x.hair"),
            "x.hair: the hairs' segment counts need 4 points but the header says 3");
  std::string nan = hairHeader(1, 2, 3);
  appendRaw(nan, std::uint16_t{1});
  for (const float v : {0.F, 0.F, 0.F, 0.F, std::nanf(""), 0.F}) appendRaw(nan, v);
  EXPECT_EQ(errorOf(nan, ExportFormat::Hair, "x.hair"), "x.hair: point 1 is not finite");
}

TEST(StrandImport, MalformedObjFilesAreRefusedInOneLineNamingTheLine) {
  const ExportFormat obj = ExportFormat::Obj;
  EXPECT_EQ(errorOf("v 0 0\n", obj, "x.obj"), "x.obj:1: vertex needs 3 coordinates");
  EXPECT_EQ(errorOf("v 0 0 zero\n", obj, "x.obj"), "x.obj:1: bad vertex coordinate 'zero'");
  EXPECT_EQ(errorOf("v 0 0 0\nv 0 nan 0\n", obj, "x.obj"),
            "x.obj:2: vertex coordinate is not finite");
  EXPECT_EQ(errorOf("v 0 0 0\nl 0 1\n", obj, "x.obj"),
            "x.obj:2: vertex index 0 (OBJ indices count from 1)");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nl 1 2\nl 2 3\n", obj, "x.obj"),
            "x.obj:4: vertex index 3 is past the last vertex (2)");
  EXPECT_EQ(errorOf("v 0 0 0\nl -1 -2\n", obj, "x.obj"),
            "x.obj:2: vertex index -2 reaches before the first vertex");
  EXPECT_EQ(errorOf("v 0 0 0\nl 1 x\n", obj, "x.obj"), "x.obj:2: bad vertex index 'x'");
  EXPECT_EQ(errorOf("v 0 0 " + std::string(100, 'x') + "\x1b\n", obj, "x\n.obj"),
            "x\\n.obj:1: bad vertex coordinate '" + std::string(40, 'x') + "...'");
  EXPECT_EQ(errorOf("v 0 0 0\nl\n", obj, "x.obj"), "x.obj:2: l record without vertex indices");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", obj, "x.obj"),
            "x.obj: 3 vertices but no line (l) records: a mesh, not strands");
}

TEST(StrandImport, MalformedVtpFilesAreRefusedInOneLine) {
  const ExportFormat vtp = ExportFormat::Vtp;
  const std::string good = asciiVtp();
  auto with = [&](const std::string& from, const std::string& to) {
    std::string out = good;
    const auto at = out.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return out.replace(at, from.size(), to);
  };
  EXPECT_EQ(errorOf("{}", vtp, "x.vtp"), "x.vtp: not a VTK XML file (no <VTKFile> element)");
  EXPECT_EQ(errorOf(with("PolyData\" version", "ImageData\" version"), vtp, "x.vtp"),
            "x.vtp: a VTK XML ImageData file, not PolyData");
  EXPECT_EQ(
      errorOf(with("byte_order", "compressor=\"vtkZLibDataCompressor\" byte_order"), vtp, "x.vtp"),
      "x.vtp: compressed data (vtkZLibDataCompressor) is not read: save the .vtp uncompressed");
  EXPECT_EQ(
      errorOf(with("</PolyData>", "</PolyData><AppendedData encoding=\"raw\">_</AppendedData>"),
              vtp, "x.vtp"),
      "x.vtp: appended data is not read: save the .vtp with inline data (ascii or binary)");
  EXPECT_EQ(errorOf(with("LittleEndian", "BigEndian"), vtp, "x.vtp"),
            "x.vtp: big-endian data is not read: save the .vtp little-endian");
  EXPECT_EQ(errorOf(good.substr(0, good.find("</Lines>")), vtp, "x.vtp"),
            "x.vtp: <VTKFile> is not closed (the file is cut short?)");
  EXPECT_EQ(errorOf(with("NumberOfPoints=\"6\"", "NumberOfPoints=\"7\""), vtp, "x.vtp"),
            "x.vtp: Points holds 18 values but NumberOfPoints=\"7\" needs 3 per point");
  EXPECT_EQ(errorOf(with("NumberOfLines=\"3\"", "NumberOfLines=\"0\""), vtp, "x.vtp"),
            "x.vtp: a Piece of 6 points but no lines: not strands");
  EXPECT_EQ(errorOf(with("0 1 2 3 4 5", "0 1 2 3 4 6"), vtp, "x.vtp"),
            "x.vtp: Lines connectivity index 6 is not a point (0 to 5)");
  EXPECT_EQ(errorOf(with("3 5 6", "3 5 7"), vtp, "x.vtp"),
            "x.vtp: Lines offsets end at 7 but connectivity holds 6 indices");
  EXPECT_EQ(errorOf(with("3 5 6", "5 3 6"), vtp, "x.vtp"), "x.vtp: Lines offsets decrease (3)");
  EXPECT_EQ(errorOf(with("9 9 9", "9 nan 9"), vtp, "x.vtp"), "x.vtp: point 5 is not finite");
  EXPECT_EQ(
      errorOf(with("</Lines>",
                   "</Lines><CellData><DataArray type=\"UInt8\" Name=\"stop\" format=\"ascii\">"
                   "0 9 1</DataArray></CellData>"),
              vtp, "x.vtp"),
      "x.vtp: cell array \"stop\": value 9 is not a stop reason (0 to 5)");
  EXPECT_EQ(
      errorOf(with("format=\"ascii\">0 1", "format=\"appended\" offset=\"0\">0 1"), vtp, "x.vtp"),
      "x.vtp: DataArray \"connectivity\": appended data is not read (write inline data)");
  // (with the default UInt32 header the first 4 bytes are the byte count)
  std::string lying;
  appendRaw(lying, std::uint32_t{0xFFFFFFF0U});
  appendRaw(lying, std::int64_t{0});
  EXPECT_EQ(
      errorOf(with("format=\"ascii\">0 1 2 3 4 5", "format=\"binary\">" + base64(lying)), vtp,
              "x.vtp"),
      "x.vtp: DataArray \"connectivity\": header says 4294967280 bytes but the array holds 8");
  EXPECT_EQ(errorOf(with("type=\"Int32\" Name=\"offsets\"", "type=\"Float32\" Name=\"offsets\""),
                    vtp, "x.vtp"),
            "x.vtp: DataArray \"offsets\": expected an integer type, not Float32");
}

TEST(StrandImport, MalformedUsdaFilesAreRefusedInOneLine) {
  const ExportFormat usda = ExportFormat::Usda;
  const std::string head =
      "#usda 1.0\ndef BasisCurves \"H\"\n{\n    uniform token type = \"linear\"\n";
  EXPECT_EQ(
      errorOf("PXR-USDC\x01\x02", usda, "x.usd"),
      "x.usd: binary USD (usdc) is not read: convert it to text with usdcat FILE -o FILE.usda");
  EXPECT_EQ(errorOf("hello", usda, "x.usda"),
            "x.usda: not a USD text file (it does not start with #usda)");
  EXPECT_EQ(errorOf("#usda 1.0\ndef Xform \"X\" {}\n", usda, "x.usda"),
            "x.usda: no BasisCurves prim");
  EXPECT_EQ(
      errorOf("#usda 1.0\ndef BasisCurves \"H\" { int[] curveVertexCounts = [2]\n"
              "point3f[] points = [(0,0,0), (1,1,1)] }\n",
              usda, "x.usda"),
      "x.usda: prim \"H\": curve type \"cubic\" is not read (linear BasisCurves only; cubic is "
      "USD's default)");
  EXPECT_EQ(
      errorOf(head + "int[] curveVertexCounts = [3]\npoint3f[] points = [(0,0,0), (1,1,1)]\n}\n",
              usda, "x.usda"),
      "x.usda: prim \"H\": curveVertexCounts value 3 is out of range");
  EXPECT_EQ(
      errorOf(head + "int[] curveVertexCounts = [1]\npoint3f[] points = [(0,0,0), (1,1,1)]\n}\n",
              usda, "x.usda"),
      "x.usda: prim \"H\": curveVertexCounts add up to 1 points but points holds 2");
  EXPECT_EQ(
      errorOf(head + "int[] curveVertexCounts = [2]\npoint3f[] points = [(0,0,0), (1,inf,1)]\n}\n",
              usda, "x.usda"),
      "x.usda: prim \"H\": points[1] is not finite");
  EXPECT_EQ(
      errorOf(head + "int[] curveVertexCounts = [2]\npoint3f[] points = [(0,0,0), (1,1)]\n}\n",
              usda, "x.usda"),
      "x.usda: prim \"H\": points[1] is not an (x, y, z) tuple");
  EXPECT_EQ(errorOf(head + "int[] curveVertexCounts = [2]\npoint3f[] points = [(0,0,0), (1,1,1)]\n"
                           "int[] primvars:stop = [8]\n}\n",
                    usda, "x.usda"),
            "x.usda: prim \"H\": primvars:stop: value 8 is out of range");
  EXPECT_EQ(errorOf(head + "int[] curveVertexCounts = [2]\n", usda, "x.usda"),
            "x.usda: prim \"H\" is not closed");
  EXPECT_EQ(errorOf("#usda 1.0\n(\n metersPerUnit = -1\n)\n", usda, "x.usda"),
            "x.usda: metersPerUnit is not a positive number");
}

TEST(StrandImport, FileErrorsNameThePath) {
  const test::TempDir dir;
  EXPECT_EQ(importFormatFor("a/b.ply").error().message,
            "a/b.ply: unknown strand format '.ply' (expected .hair, .obj, .vtp or .usda)");
  EXPECT_EQ(importFormatFor("b").error().message,
            "b: no extension to tell the strand format (expected .hair, .obj, .vtp or .usda)");
  EXPECT_EQ(
      importFormatFor("b.usdc").error().message,
      "b.usdc: binary USD (usdc) is not read: convert it to text with usdcat FILE -o FILE.usda");
  EXPECT_EQ(importFormatFor("f.vti").error().message,
            "f.vti: .vti holds a vector field, not strands (expected .hair, .obj, .vtp or .usda)");
  EXPECT_EQ(*importFormatFor("x.USD"), ExportFormat::Usda);
  const auto missing = dir.path() / "none.hair";
  EXPECT_EQ(readStrands(missing).error().message,
            missing.string() + ": cannot open (no such file)");
  std::filesystem::create_directories(dir.path() / "d.obj");
  EXPECT_EQ(readStrands(dir.path() / "d.obj").error().message,
            (dir.path() / "d.obj").string() + ": cannot open (is a directory)");
  const auto usdc = dir.file("bin.usd", "PXR-USDC\x01\x02");
  EXPECT_EQ(readStrands(usdc).error().message,
            usdc.string() +
                ": binary USD (usdc) is not read: convert it to text with usdcat FILE "
                "-o FILE.usda");
  EXPECT_EQ(parseStrands("", ExportFormat::Vti, "f.vti").error().message,
            "f.vti: .vti holds a vector field, not strands (expected .hair, .obj, .vtp or .usda)");
}

// === Mutation: every damaged file is read or refused in one line, never a crash

/// A successful read is a well-formed StrandSet of finite points; a refusal is one line that
/// starts with the file name.
void expectReadOrOneLine(const Expected<StrandImport>& read, const std::string& name,
                         std::size_t& refused) {
  if (!read) {
    ++refused;
    const std::string& message = read.error().message;
    ASSERT_EQ(message.find('\n'), std::string::npos) << message;
    ASSERT_EQ(message.rfind(name + ":", 0), 0U) << message;
    return;
  }
  const StrandSet& s = read->strands;
  ASSERT_FALSE(s.offsets.empty());
  ASSERT_EQ(s.offsets.front(), 0U);
  ASSERT_EQ(s.offsets.back(), s.pointCount());
  ASSERT_EQ(s.wisp.size(), s.strandCount());
  ASSERT_EQ(s.master.size(), s.strandCount());
  ASSERT_EQ(s.stop.size(), s.strandCount());
  for (std::size_t i = 0; i < s.strandCount(); ++i) {
    ASSERT_GE(s.size(i), 2U);
    ASSERT_LE(s.master[i], 1U);
    ASSERT_LT(static_cast<int>(s.stop[i]), kStopReasonCount);
  }
  for (const Eigen::Vector3d& p : s.points) ASSERT_TRUE(p.allFinite());
}

/// One random damage: a cut, flipped bytes, a large number written over 4 bytes, a deleted,
/// doubled or inserted run.
std::string mutate(const std::string& bytes, std::mt19937& random) {
  std::string out = bytes;
  auto position = [&](std::size_t size) {
    return std::uniform_int_distribution<std::size_t>(0, size)(random);
  };
  const int kind = std::uniform_int_distribution<int>(0, 5)(random);
  const std::size_t at = position(out.size());
  const std::size_t length = std::min<std::size_t>(position(64), out.size() - at);
  switch (kind) {
    case 0:
      out.resize(at);
      break;
    case 1:
      for (int k = 0; k < 8 && !out.empty(); ++k) {
        out[position(out.size() - 1)] = static_cast<char>(random() & 0xFF);
      }
      break;
    case 2: {
      static const char* const kLarge[] = {
          "\xff\xff\xff\xff", "\xff\xff\xff\x7f", "\x00\x00\x00\x80", "9999", "-999", "1e30"};
      const std::string large(kLarge[random() % 6], 4);
      out.replace(at, std::min<std::size_t>(4, out.size() - at), large);
      break;
    }
    case 3:
      out.erase(at, length);
      break;
    case 4:
      out.insert(position(out.size()), out.substr(at, length));
      break;
    default: {
      std::string noise(position(16), '\0');
      for (char& c : noise) c = static_cast<char>(random() & 0xFF);
      out.insert(at, noise);
      break;
    }
  }
  return out;
}

TEST(StrandImport, DamagedFilesOfEveryFormatAreReadOrRefusedInOneLine) {
  const StrandSet strands = sampleStrands();
  const std::vector<std::pair<ExportFormat, std::string>> sources = {
      {ExportFormat::Vtp, formatVtp(strands)},
      {ExportFormat::Vtp, asciiVtp()},
      {ExportFormat::Vtp, vtkWrittenVtp()},
      {ExportFormat::Obj, formatObj(strands)},
      {ExportFormat::Obj, formatObj(strands, ObjOptions{true})},
      {ExportFormat::Hair, formatHair(strands)},
      {ExportFormat::Usda, formatUsda(strands)}};
  constexpr int kCasesPerSource = 1000;
  std::mt19937 random(20261217);
  for (const auto& [format, bytes] : sources) {
    std::size_t refused = 0;
    for (int c = 0; c < kCasesPerSource; ++c) {
      const std::string damaged = mutate(bytes, random);
      expectReadOrOneLine(parseStrandImport(damaged, format, "m"), "m", refused);
      if (HasFatalFailure()) return;
    }
    // Both outcomes occur: the damage reaches the checks, and not every read is refused.
    EXPECT_GT(refused, 0U);
    EXPECT_LT(refused, static_cast<std::size_t>(kCasesPerSource));
  }
}

}  // namespace
}  // namespace hf

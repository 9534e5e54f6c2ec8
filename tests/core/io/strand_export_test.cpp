// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/strand_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hf/exception.h"
#include "hf/io/document_io.h"
#include "hf/pipeline.h"
#include "support/temp_dir.h"

namespace hf {
namespace {

namespace fs = std::filesystem;

static_assert(std::endian::native == std::endian::little, "the readers below assume it");

// === Builders

/// Three strands: 3 nodes (master, wisp 0), 1 node (wisp 1), 4 nodes (wisp 1).
StrandSet smallStrands() {
  StrandSet strands;
  strands.add({{0.0, 0.3, 0.0}, {0.001, 0.295, 0.01}, {0.002, 0.29, 0.02}}, 0, true,
              StopReason::WeakField);
  strands.add({{-0.05, 0.28, 0.01}}, 1, false, StopReason::MaxNodes);
  strands.add({{0.1, 0.25, -0.1}, {0.1, 0.2, -0.11}, {0.1, 0.15, -0.125}, {0.1 / 3.0, 0.1, -0.13}},
              1, false, StopReason::Collision);
  return strands;
}

VectorField smallField() {
  VectorField field;
  field.grid.origin = {-0.1, 0.05, 0.2};
  field.grid.cell = 0.01;
  field.grid.dims = {2, 3, 4};
  const auto n = static_cast<std::size_t>(field.grid.nodeCount());
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = static_cast<float>(i);
    field.vectors.emplace_back(x, 0.5F * x, -2.0F);
    field.constrained.push_back(i % 3 == 0 ? 1 : 0);
    field.hops.push_back(i % 5 == 0 ? VectorField::kBlocked : static_cast<std::int32_t>(i / 2));
    field.curve.push_back(i % 3 == 0 ? static_cast<std::int32_t>(i % 2) : -1);
  }
  return field;
}

// === Readers of our own encodings

template <class T>
T readLittleEndian(const std::string& bytes, std::size_t offset) {
  T value{};
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

std::string decodeBase64(const std::string& text) {
  std::string out;
  std::uint32_t buffer = 0;
  int bits = 0;
  for (const char c : text) {
    int value = -1;
    if (c >= 'A' && c <= 'Z') value = c - 'A';
    if (c >= 'a' && c <= 'z') value = c - 'a' + 26;
    if (c >= '0' && c <= '9') value = c - '0' + 52;
    if (c == '+') value = 62;
    if (c == '/') value = 63;
    if (value < 0) continue;  // padding and whitespace
    buffer = (buffer << 6) | static_cast<std::uint32_t>(value);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((buffer >> bits) & 0xFFU);
    }
  }
  return out;
}

/// The value of attribute `name` in the first element whose text starts with `element`.
std::string attribute(const std::string& xml, const std::string& element, const std::string& name) {
  const auto start = xml.find("<" + element + " ");
  if (start == std::string::npos) return {};
  const auto end = xml.find('>', start);
  const std::string tag = xml.substr(start, end - start);
  const auto at = tag.find(" " + name + "=\"");
  if (at == std::string::npos) return {};
  const auto valueStart = at + name.size() + 3;
  return tag.substr(valueStart, tag.find('"', valueStart) - valueStart);
}

struct DataArray {
  std::string type;
  int components = 1;
  std::string bytes;  ///< decoded payload after the UInt64 byte-count header
};

/// Every inline binary DataArray by name, checking each header against its payload size.
std::map<std::string, DataArray> dataArrays(const std::string& xml) {
  std::map<std::string, DataArray> arrays;
  std::size_t pos = 0;
  while ((pos = xml.find("<DataArray ", pos)) != std::string::npos) {
    const auto tagEnd = xml.find('>', pos);
    const std::string tag = xml.substr(pos, tagEnd - pos + 1);
    const auto close = xml.find("</DataArray>", tagEnd);
    DataArray array;
    array.type = attribute(tag, "DataArray", "type");
    const std::string components = attribute(tag, "DataArray", "NumberOfComponents");
    array.components = components.empty() ? 1 : std::stoi(components);
    EXPECT_EQ(attribute(tag, "DataArray", "format"), "binary");
    const std::string decoded = decodeBase64(xml.substr(tagEnd + 1, close - tagEnd - 1));
    EXPECT_GE(decoded.size(), 8U);
    const auto count = readLittleEndian<std::uint64_t>(decoded, 0);
    EXPECT_EQ(count, decoded.size() - 8) << attribute(tag, "DataArray", "Name");
    array.bytes = decoded.substr(8);
    arrays[attribute(tag, "DataArray", "Name")] = array;
    pos = close;
  }
  return arrays;
}

template <class T>
std::vector<T> values(const DataArray& array) {
  std::vector<T> out(array.bytes.size() / sizeof(T));
  std::memcpy(out.data(), array.bytes.data(), out.size() * sizeof(T));
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) out.push_back(line);
  return out;
}

std::size_t countOf(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) {
    ++count;
  }
  return count;
}

std::string readText(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

/// Strand and point counts of a file in each strand format, read back from its bytes.
struct FileCounts {
  std::size_t strands = 0;
  std::size_t points = 0;
  bool operator==(const FileCounts&) const = default;
};

std::ostream& operator<<(std::ostream& out, const FileCounts& counts) {
  return out << counts.strands << " strands, " << counts.points << " points";
}

FileCounts vtpCounts(const std::string& xml) {
  const auto arrays = dataArrays(xml);
  const auto offsets = values<std::int64_t>(arrays.at("offsets"));
  const FileCounts counts{std::stoul(attribute(xml, "Piece", "NumberOfLines")),
                          std::stoul(attribute(xml, "Piece", "NumberOfPoints"))};
  EXPECT_EQ(offsets.size(), counts.strands);
  EXPECT_EQ(offsets.empty() ? 0U : static_cast<std::size_t>(offsets.back()), counts.points);
  EXPECT_EQ(values<float>(arrays.at("Points")).size(), 3 * counts.points);
  const auto s = values<float>(arrays.at("s"));
  EXPECT_EQ(s.size(), counts.points);
  for (std::size_t i = 0; i < offsets.size(); ++i) {  // every strand's s ends at 1
    EXPECT_EQ(s[static_cast<std::size_t>(offsets[i]) - 1], 1.0F) << "strand " << i;
  }
  return counts;
}

/// With `segments`, each `l a b` record is one segment and strands are runs of chained records.
FileCounts objCounts(const std::string& text, bool segments) {
  FileCounts counts;
  std::size_t vertices = 0;
  std::size_t indices = 0;
  long previousEnd = -1;
  for (const std::string& line : lines(text)) {
    if (line.rfind("v ", 0) == 0) ++vertices;
    if (line.rfind("l ", 0) != 0) continue;
    std::istringstream fields(line.substr(2));
    std::vector<long> record;
    for (long index = 0; fields >> index;) record.push_back(index);
    EXPECT_GE(record.size(), 2U) << line;
    if (segments) {
      EXPECT_EQ(record.size(), 2U) << line;
      if (record.front() != previousEnd) {
        ++counts.strands;
        ++indices;
      }
      ++indices;
      previousEnd = record.back();
    } else {
      ++counts.strands;
      indices += record.size();
    }
  }
  EXPECT_EQ(indices, vertices);
  counts.points = vertices;
  return counts;
}

FileCounts hairCounts(const std::string& bytes) {
  const FileCounts counts{readLittleEndian<std::uint32_t>(bytes, 4),
                          readLittleEndian<std::uint32_t>(bytes, 8)};
  std::size_t points = 0;
  for (std::size_t i = 0; i < counts.strands; ++i) {
    const auto segments = readLittleEndian<std::uint16_t>(bytes, 128 + 2 * i);
    EXPECT_GE(segments, 1U) << "strand " << i;  // no 0-segment strand
    points += segments + 1U;
  }
  EXPECT_EQ(points, counts.points);  // what cyHairFile's FillDirectionArray walks
  EXPECT_EQ(bytes.size(), 128 + 2 * counts.strands + 12 * counts.points);
  return counts;
}

/// The text between `key = [` and the next `]` on its line.
std::string usdaArray(const std::string& text, const std::string& key) {
  const auto at = text.find(key + " = [");
  EXPECT_NE(at, std::string::npos) << key;
  if (at == std::string::npos) return {};
  const auto start = at + key.size() + 4;
  return text.substr(start, text.find(']', start) - start);
}

FileCounts usdaCounts(const std::string& text) {
  std::istringstream countsText(usdaArray(text, "int[] curveVertexCounts"));
  FileCounts counts;
  for (std::string field; std::getline(countsText, field, ',');) {
    const std::size_t n = std::stoul(field);
    EXPECT_GE(n, 2U);
    ++counts.strands;
    counts.points += n;
  }
  EXPECT_EQ(countOf(usdaArray(text, "point3f[] points"), "("), counts.points);
  const std::string s = usdaArray(text, "float[] primvars:s");
  EXPECT_EQ(s.empty() ? 0 : countOf(s, ",") + 1, counts.points);
  for (const char* uniform : {"int[] primvars:wisp", "int[] primvars:stop"}) {
    const std::string values = usdaArray(text, uniform);
    EXPECT_EQ(values.empty() ? 0 : countOf(values, ",") + 1, counts.strands) << uniform;
  }
  return counts;
}

// === Counts

TEST(StrandExport, ExportedCountsLeaveOutRootOnlyStrands) {
  const ExportCounts counts = exportedCounts(smallStrands());
  EXPECT_EQ(counts.strands, 2U);
  EXPECT_EQ(counts.points, 7U);
  EXPECT_EQ(counts.rootOnly, 1U);
  const ExportCounts none = exportedCounts(StrandSet{});
  EXPECT_EQ(none.strands + none.points + none.rootOnly, 0U);
}

TEST(StrandExport, EveryFormatCarriesTheExportedCounts) {
  const StrandSet strands = smallStrands();
  const FileCounts expected{2, 7};
  EXPECT_EQ(vtpCounts(formatVtp(strands)), expected);
  EXPECT_EQ(objCounts(formatObj(strands), false), expected);
  EXPECT_EQ(objCounts(formatObj(strands, {.segments = true}), true), expected);
  EXPECT_EQ(hairCounts(formatHair(strands)), expected);
  EXPECT_EQ(usdaCounts(formatUsda(strands)), expected);
}

// Fig. 13's cut makes strands that stop at their root: every format must agree on what is
// written (the issue found .usda with 8 more points than .vtp and .hair, and 0-segment .hair
// strands that shift cyHairFile's directions).
TEST(StrandExport, Fig13CutAgreesInEveryFormat) {
  const auto document = readDocument(std::string(HF_TEST_DATA_DIR) + "/styles/fig13_cut.json");
  ASSERT_TRUE(document.has_value()) << document.error().message;
  Pipeline pipeline;
  const auto result = pipeline.run(*document, std::string(HF_TEST_DATA_DIR) + "/styles");
  ASSERT_TRUE(result.has_value()) << result.error().message;
  const StrandSet all = result->allStrands();
  const ExportCounts counts = exportedCounts(all);
  std::size_t rootOnly = 0;
  for (std::size_t i = 0; i < all.strandCount(); ++i) rootOnly += all.size(i) == 1 ? 1 : 0;
  EXPECT_GT(rootOnly, 0U) << "fig13_cut.json no longer cuts a strand to its root";
  EXPECT_EQ(counts.rootOnly, rootOnly);
  EXPECT_EQ(counts.strands, all.strandCount() - rootOnly);
  EXPECT_EQ(counts.points, all.pointCount() - rootOnly);
  const FileCounts expected{counts.strands, counts.points};
  EXPECT_EQ(vtpCounts(formatVtp(all)), expected);
  EXPECT_EQ(objCounts(formatObj(all), false), expected);
  EXPECT_EQ(objCounts(formatObj(all, {.segments = true}), true), expected);
  EXPECT_EQ(hairCounts(formatHair(all)), expected);
  EXPECT_EQ(usdaCounts(formatUsda(all)), expected);
}

// === Format choice

TEST(StrandExport, FormatComesFromTheExtension) {
  EXPECT_EQ(exportFormatFor("a/b.vtp").value(), ExportFormat::Vtp);
  EXPECT_EQ(exportFormatFor("b.OBJ").value(), ExportFormat::Obj);
  EXPECT_EQ(exportFormatFor("b.Hair").value(), ExportFormat::Hair);
  EXPECT_EQ(exportFormatFor("b.usda").value(), ExportFormat::Usda);
  EXPECT_EQ(exportFormatFor("field.vti").value(), ExportFormat::Vti);
  const auto bad = exportFormatFor("out/hair.xyz");
  ASSERT_FALSE(bad.has_value());
  EXPECT_EQ(bad.error().code, ErrorCode::BadParameter);
  EXPECT_EQ(bad.error().message,
            "out/hair.xyz: unknown output format '.xyz' (expected .vtp, .obj, .hair, .usda or "
            ".vti)");
  const auto none = exportFormatFor("hair");
  ASSERT_FALSE(none.has_value());
  EXPECT_EQ(none.error().code, ErrorCode::BadParameter);
}

// === OBJ

TEST(StrandExport, ObjHasOneVertexPerPointAndOneLinePerStrand) {
  const StrandSet strands = smallStrands();
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::string> polylines;
  for (const std::string& line : lines(formatObj(strands))) {
    if (line.rfind("v ", 0) == 0) {
      std::istringstream fields(line.substr(2));
      Eigen::Vector3d p;
      fields >> p.x() >> p.y() >> p.z();
      vertices.push_back(p);
    } else if (line.rfind("l ", 0) == 0) {
      polylines.push_back(line);
    } else {
      EXPECT_TRUE(line.empty() || line[0] == '#') << line;
    }
  }
  ASSERT_EQ(vertices.size(), strands.pointCount() - 1);
  constexpr double kFloatTolerance = 1e-7;  // the OBJ holds single-precision values
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const std::size_t source = i < 3 ? i : i + 1;  // strand 1 (point 3) is left out
    EXPECT_NEAR((vertices[i] - strands.points[source]).norm(), 0.0, kFloatTolerance);
  }
  // The one-node strand is left out (ExportCounts' rule): 7 vertices, 2 lines.
  ASSERT_EQ(vertices.size(), 7U);
  EXPECT_EQ(polylines, (std::vector<std::string>{"l 1 2 3", "l 4 5 6 7"}));
}

TEST(StrandExport, ObjSegmentsGiveOneTwoIndexLinePerSegment) {
  const std::string text = formatObj(smallStrands(), ObjOptions{.segments = true});
  std::vector<std::string> records;
  std::size_t vertices = 0;
  for (const std::string& line : lines(text)) {
    if (line.rfind("l ", 0) == 0) records.push_back(line);
    if (line.rfind("v ", 0) == 0) ++vertices;
  }
  EXPECT_EQ(vertices, 7U);
  EXPECT_EQ(records, (std::vector<std::string>{"l 1 2", "l 2 3", "l 4 5", "l 5 6", "l 6 7"}));
  EXPECT_NE(text.find("# HairFlow strands: 2 strands, 7 vertices, 5 2-vertex lines"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("# 1 strands that stopped at their root are left out"), std::string::npos);
  EXPECT_NE(text.find("units: metres; axes: right-handed, +Y up"), std::string::npos);
}

// === .hair

TEST(StrandExport, HairHeaderAndArraysReadBack) {
  const StrandSet strands = smallStrands();
  const std::string bytes = formatHair(strands);
  // The one-node strand is left out: a 0-segment strand would shift the directions of every
  // later strand in readers that skip it (cyHairFile's FillDirectionArray).
  ASSERT_EQ(bytes.size(), 128U + 2 * 2 + 7 * 12);
  EXPECT_EQ(bytes.substr(0, 4), "HAIR");
  EXPECT_EQ(readLittleEndian<std::uint32_t>(bytes, 4), 2U);   // hair count
  EXPECT_EQ(readLittleEndian<std::uint32_t>(bytes, 8), 7U);   // point count
  EXPECT_EQ(readLittleEndian<std::uint32_t>(bytes, 12), 3U);  // segments and points arrays
  EXPECT_GT(readLittleEndian<float>(bytes, 20), 0.0F);        // default thickness
  EXPECT_EQ(std::string(bytes.c_str() + 40),
            "HairFlow .hair v1; units: metres; axes: right-handed, +Y up; root first");
  EXPECT_EQ(bytes[127], '\0');
  EXPECT_EQ(readLittleEndian<std::uint16_t>(bytes, 128), 2U);
  EXPECT_EQ(readLittleEndian<std::uint16_t>(bytes, 130), 3U);
  for (std::size_t i = 0; i < 7; ++i) {
    const std::size_t source = i < 3 ? i : i + 1;
    for (std::size_t a = 0; a < 3; ++a) {
      EXPECT_EQ(readLittleEndian<float>(bytes, 132 + 12 * i + 4 * a),
                static_cast<float>(strands.points[source][static_cast<Eigen::Index>(a)]));
    }
  }
}

TEST(StrandExport, HairRejectsStrandsBeyondTheSegmentLimit) {
  StrandSet strands;
  strands.add(std::vector<Eigen::Vector3d>(65536, Eigen::Vector3d::Zero()), 0, true,
              StopReason::MaxNodes);
  EXPECT_EQ(readLittleEndian<std::uint16_t>(formatHair(strands), 128), 65535U);
  strands.add(std::vector<Eigen::Vector3d>(65537, Eigen::Vector3d::Zero()), 0, true,
              StopReason::MaxNodes);
  EXPECT_THROW(formatHair(strands), InvalidInput);
}

// === .usda

TEST(StrandExport, UsdaHoldsOneLinearBasisCurvesPrim) {
  const std::string text = formatUsda(smallStrands());
  EXPECT_EQ(text.rfind("#usda 1.0\n", 0), 0U);
  // The one-node strand is left out: linear curves need two vertices.
  for (const char* expected :
       {"upAxis = \"Y\"", "metersPerUnit = 1", "def BasisCurves \"Hair\"",
        "uniform token type = \"linear\"", "int[] curveVertexCounts = [3, 4]",
        "int[] primvars:wisp = [0, 1] (", "int[] primvars:master = [1, 0] (",
        "int[] primvars:stop = [0, 3] (", "interpolation = \"constant\"",
        "float[] primvars:s = [0, 0.5, 1, 0, 0.33333334, 0.6666667, 1] (",
        "interpolation = \"vertex\"",
        "point3f[] points = [(0, 0.3, 0), (0.001, 0.295, 0.01), (0.002, 0.29, 0.02), "
        "(0.1, 0.25, -0.1)"}) {
    EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
  }
  // The extent is the point bounds padded by half the 0.1 mm width.
  const std::string extentKey = "float3[] extent = [";
  std::string extentText = text.substr(text.find(extentKey) + extentKey.size());
  extentText = extentText.substr(0, extentText.find(']'));
  for (char& c : extentText) c = (c == '(' || c == ')' || c == ',') ? ' ' : c;
  std::istringstream extentFields(extentText);
  std::vector<double> extent(6);
  for (double& value : extent) extentFields >> value;
  constexpr double kFloatTolerance = 1e-7;
  const std::vector<double> expectedExtent{-0.00005, 0.09995, -0.13005,
                                           0.10005,  0.30005, 0.02005};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(extent[i], expectedExtent[i], kFloatTolerance) << i;
  }
  EXPECT_EQ(countOf(text, "interpolation = \"uniform\""), 3U);
  const auto pointsLine = text.substr(text.find("point3f[] points"));
  EXPECT_EQ(countOf(pointsLine.substr(0, pointsLine.find('\n')), "("), 7U);
}

// === .vtp

TEST(StrandExport, VtpIsWellFormedPolyData) {
  const StrandSet strands = smallStrands();
  const std::string xml = formatVtp(strands);
  EXPECT_EQ(attribute(xml, "VTKFile", "type"), "PolyData");
  EXPECT_EQ(attribute(xml, "VTKFile", "header_type"), "UInt64");
  EXPECT_EQ(attribute(xml, "VTKFile", "byte_order"), "LittleEndian");
  // The one-node strand is left out: VTK rejects one-point lines.
  EXPECT_EQ(attribute(xml, "Piece", "NumberOfPoints"), "7");
  EXPECT_EQ(attribute(xml, "Piece", "NumberOfLines"), "2");
  EXPECT_EQ(countOf(xml, "<DataArray "), countOf(xml, "</DataArray>"));

  const auto arrays = dataArrays(xml);
  ASSERT_EQ(arrays.size(), 7U + 4U);  // 7 data arrays, 4 field-data strings
  EXPECT_EQ(arrays.at("Points").type, "Float32");
  EXPECT_EQ(arrays.at("Points").components, 3);
  const auto points = values<float>(arrays.at("Points"));
  ASSERT_EQ(points.size(), 21U);
  for (std::size_t i = 0; i < 7; ++i) {
    const std::size_t source = i < 3 ? i : i + 1;
    for (std::size_t a = 0; a < 3; ++a) {
      const double expected = strands.points[source][static_cast<Eigen::Index>(a)];
      EXPECT_EQ(points[3 * i + a], static_cast<float>(expected));
    }
  }
  EXPECT_EQ(arrays.at("connectivity").type, "Int64");
  EXPECT_EQ(values<std::int64_t>(arrays.at("connectivity")),
            (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(values<std::int64_t>(arrays.at("offsets")), (std::vector<std::int64_t>{3, 7}));
  EXPECT_EQ(arrays.at("wisp").type, "Int32");
  EXPECT_EQ(values<std::int32_t>(arrays.at("wisp")), (std::vector<std::int32_t>{0, 1}));
  EXPECT_EQ(arrays.at("master").type, "UInt8");
  EXPECT_EQ(values<std::uint8_t>(arrays.at("master")), (std::vector<std::uint8_t>{1, 0}));
  EXPECT_EQ(arrays.at("stop").type, "UInt8");
  EXPECT_EQ(values<std::uint8_t>(arrays.at("stop")), (std::vector<std::uint8_t>{0, 3}));
  EXPECT_EQ(arrays.at("s").type, "Float32");
  // s reaches 1 at every tip.
  EXPECT_EQ(values<float>(arrays.at("s")),
            (std::vector<float>{0.0F, 0.5F, 1.0F, 0.0F, static_cast<float>(1.0 / 3.0),
                                static_cast<float>(2.0 / 3.0), 1.0F}));
  EXPECT_EQ(arrays.at("units").type, "String");
  EXPECT_EQ(arrays.at("units").bytes, std::string("metres", 7));  // with its NUL
  EXPECT_EQ(arrays.at("axes").bytes, std::string("right-handed, +Y up", 20));
}

TEST(StrandExport, VtpOfNoStrandsIsEmptyButValid) {
  const std::string xml = formatVtp(StrandSet{});
  EXPECT_EQ(attribute(xml, "Piece", "NumberOfPoints"), "0");
  EXPECT_EQ(attribute(xml, "Piece", "NumberOfLines"), "0");
  const auto arrays = dataArrays(xml);
  ASSERT_EQ(arrays.size(), 11U);
  for (const auto& [name, array] : arrays) {
    if (array.type != "String") {
      EXPECT_TRUE(array.bytes.empty()) << name;
    }
  }
}

// === .vti

TEST(StrandExport, VtiIsWellFormedImageData) {
  const VectorField field = smallField();
  const std::string xml = formatVti(field);
  EXPECT_EQ(attribute(xml, "VTKFile", "type"), "ImageData");
  EXPECT_EQ(attribute(xml, "ImageData", "WholeExtent"), "0 1 0 2 0 3");
  EXPECT_EQ(attribute(xml, "Piece", "Extent"), "0 1 0 2 0 3");
  EXPECT_EQ(attribute(xml, "ImageData", "Origin"), "-0.1 0.05 0.2");
  EXPECT_EQ(attribute(xml, "ImageData", "Spacing"), "0.01 0.01 0.01");
  EXPECT_EQ(attribute(xml, "PointData", "Vectors"), "vectors");

  const auto arrays = dataArrays(xml);
  ASSERT_EQ(arrays.size(), 5U + 5U);  // 5 point arrays, 5 field-data strings
  EXPECT_EQ(arrays.at("units").bytes, std::string("metres", 7));
  EXPECT_NE(arrays.at("hops_legend").bytes.find("-2 inside the head"), std::string::npos);
  EXPECT_NE(arrays.at("curve_legend").bytes.find("-1 for every other node"), std::string::npos);
  EXPECT_NE(xml.find("<FieldData>"), std::string::npos);
  const std::size_t n = 24;
  EXPECT_EQ(arrays.at("vectors").type, "Float32");
  EXPECT_EQ(arrays.at("vectors").components, 3);
  const auto vectors = values<float>(arrays.at("vectors"));
  const auto magnitude = values<float>(arrays.at("magnitude"));
  ASSERT_EQ(vectors.size(), 3 * n);
  ASSERT_EQ(magnitude.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t a = 0; a < 3; ++a) {
      EXPECT_EQ(vectors[3 * i + a], field.vectors[i][static_cast<Eigen::Index>(a)]);
    }
    EXPECT_EQ(magnitude[i], field.vectors[i].norm());
  }
  EXPECT_EQ(arrays.at("constrained").type, "UInt8");
  EXPECT_EQ(values<std::uint8_t>(arrays.at("constrained")), field.constrained);
  EXPECT_EQ(arrays.at("hops").type, "Int32");
  EXPECT_EQ(values<std::int32_t>(arrays.at("hops")), field.hops);
  EXPECT_EQ(arrays.at("curve").type, "Int32");
  EXPECT_EQ(values<std::int32_t>(arrays.at("curve")), field.curve);
}

// === Writing files

class StrandExportFiles : public ::testing::Test {
 protected:
  const test::TempDir temp_;  // a fresh folder named after the test, removed afterwards
  const fs::path dir_ = temp_.path();
};

TEST_F(StrandExportFiles, WriteStrandsPicksTheFormatByExtension) {
  const StrandSet strands = smallStrands();
  ASSERT_TRUE(writeStrands(strands, dir_ / "a.vtp").has_value());
  ASSERT_TRUE(writeStrands(strands, dir_ / "a.OBJ").has_value());
  ASSERT_TRUE(writeStrands(strands, dir_ / "a.hair").has_value());
  ASSERT_TRUE(writeStrands(strands, dir_ / "a.usda").has_value());
  EXPECT_EQ(readText(dir_ / "a.vtp"), formatVtp(strands));
  EXPECT_EQ(readText(dir_ / "a.OBJ"), formatObj(strands));
  EXPECT_EQ(readText(dir_ / "a.hair"), formatHair(strands));
  EXPECT_EQ(readText(dir_ / "a.usda"), formatUsda(strands));

  const auto vti = writeStrands(strands, dir_ / "a.vti");
  ASSERT_FALSE(vti.has_value());
  EXPECT_EQ(vti.error().code, ErrorCode::BadParameter);
  const auto unknown = writeStrands(strands, dir_ / "a.ply");
  ASSERT_FALSE(unknown.has_value());
  EXPECT_EQ(unknown.error().code, ErrorCode::BadParameter);
  EXPECT_FALSE(fs::exists(dir_ / "a.vti"));
  EXPECT_FALSE(fs::exists(dir_ / "a.ply"));
}

TEST_F(StrandExportFiles, WriteStrandsReportsTooLongHairStrands) {
  StrandSet strands;
  strands.add(std::vector<Eigen::Vector3d>(65537, Eigen::Vector3d::Zero()), 0, true,
              StopReason::MaxNodes);
  const auto result = writeStrands(strands, dir_ / "long.hair");
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::BadParameter);
  EXPECT_NE(result.error().message.find("65537"), std::string::npos) << result.error().message;
  EXPECT_FALSE(fs::exists(dir_ / "long.hair"));
}

TEST_F(StrandExportFiles, WriteFieldWritesVtiOnly) {
  const VectorField field = smallField();
  ASSERT_TRUE(writeField(field, dir_ / "field.vti").has_value());
  EXPECT_EQ(readText(dir_ / "field.vti"), formatVti(field));
  const auto wrong = writeField(field, dir_ / "field.vtp");
  ASSERT_FALSE(wrong.has_value());
  EXPECT_EQ(wrong.error().code, ErrorCode::BadParameter);
  EXPECT_FALSE(fs::exists(dir_ / "field.vtp"));
}

TEST_F(StrandExportFiles, WriteFailureIsReported) {
  const auto result = writeStrands(smallStrands(), dir_ / "missing" / "a.obj");
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::WriteFailed);
}

}  // namespace
}  // namespace hf

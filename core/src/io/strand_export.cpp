// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/strand_export.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <initializer_list>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "hf/assert.h"
#include "hf/exception.h"
#include "hf/file_extension.h"
#include "hf/io/atomic_file.h"

namespace hf {

namespace {

// === Number text and little-endian bytes

/// Shortest decimal text that reads back as exactly `value` (float or double).
template <class T>
void appendNumber(std::string& out, T value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

template <class T>
std::string numberText(T value) {
  std::string out;
  appendNumber(out, value);
  return out;
}

/// Appends `value` as little-endian bytes, whatever the host's byte order.
template <class T>
void appendLittleEndian(std::string& out, T value) {
  static_assert(std::is_trivially_copyable_v<T>);
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const auto triple = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i]) << 16 |
                                                   static_cast<unsigned char>(bytes[i + 1]) << 8 |
                                                   static_cast<unsigned char>(bytes[i + 2]));
    out += kAlphabet[(triple >> 18) & 63U];
    out += kAlphabet[(triple >> 12) & 63U];
    out += kAlphabet[(triple >> 6) & 63U];
    out += kAlphabet[triple & 63U];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t triple = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i]) << 16);
    if (rest == 2) {
      triple |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1]) << 8);
    }
    out += kAlphabet[(triple >> 18) & 63U];
    out += kAlphabet[(triple >> 12) & 63U];
    out += rest == 2 ? kAlphabet[(triple >> 6) & 63U] : '=';
    out += '=';
  }
  return out;
}

// === VTK XML

/// One inline binary DataArray: VTK's uncompressed layout is base64 of a UInt64 byte count
/// (header_type="UInt64") followed by the raw little-endian values, encoded as one stream.
void appendDataArray(std::string& out, const char* type, const char* name, int components,
                     const std::string& raw, const char* indent) {
  std::string block;
  block.reserve(raw.size() + sizeof(std::uint64_t));
  appendLittleEndian(block, static_cast<std::uint64_t>(raw.size()));
  block += raw;
  out += indent;
  out += "<DataArray type=\"";
  out += type;
  out += "\" Name=\"";
  out += name;
  out += '"';
  if (components != 1) out += " NumberOfComponents=\"" + std::to_string(components) + '"';
  out += " format=\"binary\">\n";
  out += indent;
  out += "  ";
  out += base64(block);
  out += '\n';
  out += indent;
  out += "</DataArray>\n";
}

constexpr const char* kVtkHeader =
    "<?xml version=\"1.0\"?>\n"
    "<!-- Written by HairFlow -->\n";

/// Text that means the same in every format that can say it.
constexpr const char* kUnits = "metres";
constexpr const char* kAxes = "right-handed, +Y up";
constexpr const char* kSource = "HairFlow (Wang, Sun and Zhang 2009)";
/// The .hair info string (88 bytes with its NUL padding): the writer and this layout's version.
constexpr const char* kHairInfo =
    "HairFlow .hair v1; units: metres; axes: right-handed, +Y up; root first";

/// A `<FieldData>` block of one-tuple String arrays: VTK's binary layout of a string array is
/// its strings, each ended by a NUL byte.
void appendFieldData(std::string& out,
                     std::initializer_list<std::pair<const char*, std::string>> strings,
                     const char* indent) {
  out += indent;
  out += "<FieldData>\n";
  const std::string inner = std::string(indent) + "  ";
  for (const auto& [name, value] : strings) {
    std::string block;
    std::string raw = value;
    raw += '\0';
    appendLittleEndian(block, static_cast<std::uint64_t>(raw.size()));
    block += raw;
    out += inner + "<DataArray type=\"String\" Name=\"" + name +
           "\" NumberOfTuples=\"1\" format=\"binary\">\n";
    out += inner + "  " + base64(block) + '\n';
    out += inner + "</DataArray>\n";
  }
  out += indent;
  out += "</FieldData>\n";
}

/// The StrandSet invariants every format relies on (a bug, not user input, if broken).
void assertWellFormed(const StrandSet& strands) {
  HF_ASSERT(!strands.offsets.empty() && strands.offsets.front() == 0 &&
                strands.offsets.back() == strands.pointCount(),
            "strand offsets span the points");
  HF_ASSERT(strands.wisp.size() == strands.strandCount() &&
                strands.master.size() == strands.strandCount() &&
                strands.stop.size() == strands.strandCount(),
            "per-strand arrays match the strand count");
  for (std::size_t i = 0; i < strands.strandCount(); ++i) {
    HF_ASSERT(strands.offsets[i] < strands.offsets[i + 1], "a strand has at least its root");
  }
}

/// Whether the strand formats write strand i (ExportCounts' rule: two nodes or more).
bool written(const StrandSet& strands, std::size_t i) { return strands.size(i) >= 2; }

/// The strands the formats write, in order.
std::vector<std::size_t> writtenStrands(const StrandSet& strands) {
  std::vector<std::size_t> out;
  out.reserve(strands.strandCount());
  for (std::size_t i = 0; i < strands.strandCount(); ++i) {
    if (written(strands, i)) out.push_back(i);
  }
  return out;
}

// === .hair limits

constexpr std::size_t kHairMaxNodes = 65536;  // segment counts are unsigned short

/// Why `strands` cannot be written as .hair, if it cannot.
std::optional<std::string> hairProblem(const StrandSet& strands) {
  for (std::size_t i = 0; i < strands.strandCount(); ++i) {
    const std::size_t n = strands.size(i);
    if (n > kHairMaxNodes) {
      return "strand " + std::to_string(i) + " has " + std::to_string(n) +
             " nodes; the .hair format allows at most 65,536";
    }
  }
  if (strands.strandCount() > std::numeric_limits<std::uint32_t>::max() ||
      strands.pointCount() > std::numeric_limits<std::uint32_t>::max()) {
    return std::string("too many strands or points for the .hair format");
  }
  return std::nullopt;
}

}  // namespace

ExportCounts exportedCounts(const StrandSet& strands) {
  ExportCounts counts;
  for (std::size_t i = 0; i < strands.strandCount(); ++i) {
    if (written(strands, i)) {
      ++counts.strands;
      counts.points += strands.size(i);
    } else {
      ++counts.rootOnly;
    }
  }
  return counts;
}

Expected<ExportFormat> exportFormatFor(const std::filesystem::path& path) {
  const std::string extension = lowerExtension(path);
  if (extension == ".vtp") return ExportFormat::Vtp;
  if (extension == ".obj") return ExportFormat::Obj;
  if (extension == ".hair") return ExportFormat::Hair;
  if (extension == ".usda") return ExportFormat::Usda;
  if (extension == ".vti") return ExportFormat::Vti;
  if (extension.empty()) {
    return makeError(ErrorCode::BadParameter,
                     path.string() +
                         ": no extension to tell the output format (expected .vtp, .obj, .hair, "
                         ".usda or .vti)");
  }
  return makeError(ErrorCode::BadParameter,
                   path.string() + ": unknown output format '" + extension +
                       "' (expected .vtp, .obj, .hair, .usda or .vti)");
}

std::string formatVtp(const StrandSet& strands) {
  assertWellFormed(strands);
  const std::vector<std::size_t> kept = writtenStrands(strands);
  const ExportCounts counts = exportedCounts(strands);

  std::string points;
  std::string parameter;
  std::string connectivity;
  std::string offsets;
  points.reserve(counts.points * 3 * sizeof(float));
  parameter.reserve(counts.points * sizeof(float));
  connectivity.reserve(counts.points * sizeof(std::int64_t));
  offsets.reserve(counts.strands * sizeof(std::int64_t));
  std::string wisp;
  std::string master;
  std::string stop;
  std::int64_t pointEnd = 0;
  for (const std::size_t i : kept) {
    const std::size_t n = strands.size(i);
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector3d& p = strands.points[strands.offsets[i] + k];
      for (int a = 0; a < 3; ++a) appendLittleEndian(points, static_cast<float>(p[a]));
      appendLittleEndian(parameter, static_cast<float>(StrandSet::parameter(k, n)));
      appendLittleEndian(connectivity, pointEnd++);
    }
    // VTK XML offsets are the end of each cell in the connectivity array.
    appendLittleEndian(offsets, pointEnd);
    appendLittleEndian(wisp, strands.wisp[i]);
    appendLittleEndian(master, strands.master[i]);
    appendLittleEndian(stop, static_cast<std::uint8_t>(strands.stop[i]));
  }

  std::string out = kVtkHeader;
  out +=
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n"
      "  <PolyData>\n";
  appendFieldData(out,
                  {{"units", kUnits},
                   {"axes", kAxes},
                   {"source", kSource},
                   {"s_legend",
                    "point s = k/(n-1) along each strand: 0 at the root, 1 at the tip"}},
                  "    ");
  out += "    <Piece NumberOfPoints=\"" + std::to_string(counts.points) +
         "\" NumberOfVerts=\"0\" NumberOfLines=\"" + std::to_string(counts.strands) +
         "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  const char* indent = "        ";
  out += "      <PointData Scalars=\"s\">\n";
  appendDataArray(out, "Float32", "s", 1, parameter, indent);
  out += "      </PointData>\n";
  out += "      <CellData Scalars=\"wisp\">\n";
  appendDataArray(out, "Int32", "wisp", 1, wisp, indent);
  appendDataArray(out, "UInt8", "master", 1, master, indent);
  appendDataArray(out, "UInt8", "stop", 1, stop, indent);
  out += "      </CellData>\n";
  out += "      <Points>\n";
  appendDataArray(out, "Float32", "Points", 3, points, indent);
  out += "      </Points>\n";
  out += "      <Lines>\n";
  appendDataArray(out, "Int64", "connectivity", 1, connectivity, indent);
  appendDataArray(out, "Int64", "offsets", 1, offsets, indent);
  out += "      </Lines>\n";
  out += "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out;
}

std::string formatObj(const StrandSet& strands, const ObjOptions& options) {
  assertWellFormed(strands);
  const std::vector<std::size_t> kept = writtenStrands(strands);
  const ExportCounts counts = exportedCounts(strands);
  const std::size_t segments = counts.points - counts.strands;
  const std::string records = options.segments
                                  ? std::to_string(segments) + " 2-vertex lines (one per segment)"
                                  : std::to_string(counts.strands) + " polylines";
  std::string out = "# HairFlow strands: " + std::to_string(counts.strands) + " strands, " +
                    std::to_string(counts.points) + " vertices, " + records + "\n# units: " +
                    kUnits + "; axes: " + kAxes + "; each strand root first\n";
  if (counts.rootOnly > 0) {
    out += "# " + std::to_string(counts.rootOnly) +
           " strands that stopped at their root are left out\n";
  }
  out.reserve(out.size() + counts.points * 40);
  // Single precision, as every other export: 9 significant digits at most.
  for (const std::size_t i : kept) {
    for (std::uint32_t k = strands.offsets[i]; k < strands.offsets[i + 1]; ++k) {
      out += 'v';
      for (int a = 0; a < 3; ++a) {
        out += ' ';
        appendNumber(out, static_cast<float>(strands.points[k][a]));
      }
      out += '\n';
    }
  }
  std::uint64_t first = 1;  // OBJ indices count from 1
  for (const std::size_t i : kept) {
    const std::uint64_t n = strands.size(i);
    if (options.segments) {
      for (std::uint64_t k = 0; k + 1 < n; ++k) {
        out += "l ";
        appendNumber(out, first + k);
        out += ' ';
        appendNumber(out, first + k + 1);
        out += '\n';
      }
    } else {
      out += 'l';
      for (std::uint64_t k = 0; k < n; ++k) {
        out += ' ';
        appendNumber(out, first + k);
      }
      out += '\n';
    }
    first += n;
  }
  return out;
}

std::string formatHair(const StrandSet& strands) {
  assertWellFormed(strands);
  if (const auto problem = hairProblem(strands)) throw InvalidInput(*problem);
  const std::vector<std::size_t> kept = writtenStrands(strands);
  const ExportCounts counts = exportedCounts(strands);
  // Yuksel's layout: a 128-byte header, then the arrays its bit field announces.
  constexpr std::uint32_t kHasSegments = 1U << 0;
  constexpr std::uint32_t kHasPoints = 1U << 1;
  constexpr float kDefaultThickness = 0.0001F;  // metres, like the .usda widths
  constexpr std::size_t kInfoSize = 88;
  std::string out;
  out.reserve(128 + counts.strands * 2 + counts.points * 12);
  out += "HAIR";
  appendLittleEndian(out, static_cast<std::uint32_t>(counts.strands));
  appendLittleEndian(out, static_cast<std::uint32_t>(counts.points));
  appendLittleEndian(out, kHasSegments | kHasPoints);
  appendLittleEndian(out, std::uint32_t{0});  // default segments: unused, every count is given
  appendLittleEndian(out, kDefaultThickness);
  appendLittleEndian(out, 0.0F);  // default transparency
  for (const float c : {0.30F, 0.20F, 0.12F}) appendLittleEndian(out, c);  // default colour
  std::string info = std::string(kHairInfo);
  HF_ASSERT(info.size() < kInfoSize, ".hair info string fits with its NUL");
  info.resize(kInfoSize, '\0');
  out += info;
  HF_ASSERT(out.size() == 128, ".hair header is 128 bytes");
  for (const std::size_t i : kept) {
    appendLittleEndian(out, static_cast<std::uint16_t>(strands.size(i) - 1));
  }
  for (const std::size_t i : kept) {
    for (std::uint32_t k = strands.offsets[i]; k < strands.offsets[i + 1]; ++k) {
      for (int a = 0; a < 3; ++a) appendLittleEndian(out, static_cast<float>(strands.points[k][a]));
    }
  }
  return out;
}

std::string formatUsda(const StrandSet& strands) {
  assertWellFormed(strands);
  const std::vector<std::size_t> kept = writtenStrands(strands);
  constexpr float kWidth = 0.0001F;  // metres
  // The extent bounds the curves as drawn, so it reaches half a width past every point.
  Eigen::Vector3f lo = Eigen::Vector3f::Zero();
  Eigen::Vector3f hi = Eigen::Vector3f::Zero();
  bool first = true;
  for (const std::size_t i : kept) {
    for (std::uint32_t k = strands.offsets[i]; k < strands.offsets[i + 1]; ++k) {
      const Eigen::Vector3f p = strands.points[k].cast<float>();
      lo = first ? p : Eigen::Vector3f(lo.cwiseMin(p));
      hi = first ? p : Eigen::Vector3f(hi.cwiseMax(p));
      first = false;
    }
  }
  if (!first) {
    lo.array() -= kWidth / 2.0F;
    hi.array() += kWidth / 2.0F;
  }
  auto appendVector = [](std::string& text, const Eigen::Vector3f& v) {
    text += '(';
    appendNumber(text, v.x());
    text += ", ";
    appendNumber(text, v.y());
    text += ", ";
    appendNumber(text, v.z());
    text += ')';
  };
  auto appendIntArray = [&kept](std::string& text, auto valueOf) {
    text += '[';
    for (std::size_t j = 0; j < kept.size(); ++j) {
      if (j > 0) text += ", ";
      appendNumber(text, static_cast<long long>(valueOf(kept[j])));
    }
    text += ']';
  };
  auto appendUniform = [&](std::string& text, const char* name, auto valueOf) {
    text += "    int[] primvars:";
    text += name;
    text += " = ";
    appendIntArray(text, valueOf);
    text += " (\n        interpolation = \"uniform\"\n    )\n";
  };

  std::string out =
      "#usda 1.0\n"
      "(\n"
      "    defaultPrim = \"Hair\"\n"
      "    doc = \"HairFlow strands: metres, right-handed, +Y up; each curve root first\"\n"
      "    metersPerUnit = 1\n"
      "    upAxis = \"Y\"\n"
      ")\n"
      "\n"
      "def BasisCurves \"Hair\"\n"
      "{\n"
      "    uniform token type = \"linear\"\n"
      "    uniform token wrap = \"nonperiodic\"\n";
  out += "    float3[] extent = [";
  appendVector(out, lo);
  out += ", ";
  appendVector(out, hi);
  out += "]\n";
  out += "    int[] curveVertexCounts = ";
  appendIntArray(out, [&](std::size_t i) { return strands.size(i); });
  out += "\n    point3f[] points = [";
  bool firstPoint = true;
  for (const std::size_t i : kept) {
    for (std::uint32_t k = strands.offsets[i]; k < strands.offsets[i + 1]; ++k) {
      if (!firstPoint) out += ", ";
      firstPoint = false;
      appendVector(out, strands.points[k].cast<float>());
    }
  }
  out += "]\n    float[] widths = [";
  appendNumber(out, kWidth);
  out +=
      "] (\n"
      "        interpolation = \"constant\"\n"
      "    )\n";
  appendUniform(out, "wisp", [&](std::size_t i) { return strands.wisp[i]; });
  appendUniform(out, "master", [&](std::size_t i) { return strands.master[i]; });
  appendUniform(out, "stop", [&](std::size_t i) { return static_cast<int>(strands.stop[i]); });
  out += "    float[] primvars:s = [";
  firstPoint = true;
  for (const std::size_t i : kept) {
    const std::size_t n = strands.size(i);
    for (std::size_t k = 0; k < n; ++k) {
      if (!firstPoint) out += ", ";
      firstPoint = false;
      appendNumber(out, static_cast<float>(StrandSet::parameter(k, n)));
    }
  }
  out += "] (\n        interpolation = \"vertex\"\n    )\n";
  out += "}\n";
  return out;
}

std::string formatVti(const VectorField& field) {
  const Grid& grid = field.grid;
  const auto nodes = static_cast<std::size_t>(std::max<std::int64_t>(grid.nodeCount(), 0));
  HF_ASSERT(field.vectors.size() == nodes && field.constrained.size() == nodes &&
                field.hops.size() == nodes && field.curve.size() == nodes,
            "per-node arrays match the grid");
  std::string vectors;
  std::string magnitude;
  std::string constrained;
  std::string hops;
  std::string curve;
  vectors.reserve(nodes * 3 * sizeof(float));
  magnitude.reserve(nodes * sizeof(float));
  for (std::size_t i = 0; i < nodes; ++i) {
    const Eigen::Vector3f& v = field.vectors[i];
    for (int a = 0; a < 3; ++a) appendLittleEndian(vectors, v[a]);
    appendLittleEndian(magnitude, v.norm());
    appendLittleEndian(constrained, field.constrained[i]);
    appendLittleEndian(hops, field.hops[i]);
    appendLittleEndian(curve, field.curve[i]);
  }
  const std::string extent = "0 " + std::to_string(grid.dims[0] - 1) + " 0 " +
                             std::to_string(grid.dims[1] - 1) + " 0 " +
                             std::to_string(grid.dims[2] - 1);
  const std::string spacing = numberText(grid.cell);

  std::string out = kVtkHeader;
  out +=
      "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n";
  out += "  <ImageData WholeExtent=\"" + extent + "\" Origin=\"" + numberText(grid.origin.x()) +
         " " + numberText(grid.origin.y()) + " " + numberText(grid.origin.z()) +
         "\" Spacing=\"" + spacing + " " + spacing + " " + spacing + "\">\n";
  appendFieldData(
      out,
      {{"units", kUnits},
       {"axes", kAxes},
       {"source", kSource},
       {"hops_legend", "graph distance (6-neighbour hops) from the nearest constrained node; 0 "
                "constrained, -1 unreached, -2 inside the head"},
       {"curve_legend", "index of the document curve that constrains the node; -1 for every other "
                 "node"}},
      "    ");
  out += "    <Piece Extent=\"" + extent + "\">\n";
  const char* indent = "        ";
  out += "      <PointData Scalars=\"magnitude\" Vectors=\"vectors\">\n";
  appendDataArray(out, "Float32", "vectors", 3, vectors, indent);
  appendDataArray(out, "Float32", "magnitude", 1, magnitude, indent);
  appendDataArray(out, "UInt8", "constrained", 1, constrained, indent);
  appendDataArray(out, "Int32", "hops", 1, hops, indent);
  appendDataArray(out, "Int32", "curve", 1, curve, indent);
  out += "      </PointData>\n";
  out += "      <CellData>\n      </CellData>\n";
  out += "    </Piece>\n  </ImageData>\n</VTKFile>\n";
  return out;
}

Expected<std::string> formatStrands(const StrandSet& strands, ExportFormat format,
                                    const std::filesystem::path& path,
                                    const ExportOptions& options) {
  switch (format) {
    case ExportFormat::Vtp: return formatVtp(strands);
    case ExportFormat::Obj: return formatObj(strands, options.obj);
    case ExportFormat::Hair:
      if (const auto problem = hairProblem(strands)) {
        return makeError(ErrorCode::BadParameter, path.string() + ": " + *problem);
      }
      return formatHair(strands);
    case ExportFormat::Usda: return formatUsda(strands);
    case ExportFormat::Vti: break;
  }
  return makeError(ErrorCode::BadParameter,
                   path.string() +
                       ": .vti holds the vector field, not strands (expected .vtp, .obj, .hair "
                       "or .usda)");
}

Expected<void> writeStrands(const StrandSet& strands, const std::filesystem::path& path,
                            const ExportOptions& options) {
  const auto format = exportFormatFor(path);
  if (!format) return Unexpected{format.error()};
  if (auto ok = checkWritableTarget(path); !ok) return ok;
  const auto bytes = formatStrands(strands, *format, path, options);
  if (!bytes) return Unexpected{bytes.error()};
  return writeFileAtomically(path, *bytes, Durability::Atomic);
}

Expected<void> writeField(const VectorField& field, const std::filesystem::path& path) {
  const auto format = exportFormatFor(path);
  if (!format) return Unexpected{format.error()};
  if (*format != ExportFormat::Vti) {
    return makeError(ErrorCode::BadParameter,
                     path.string() + ": the vector field is written as .vti, not '" +
                         lowerExtension(path) + "'");
  }
  if (auto ok = checkWritableTarget(path); !ok) return ok;
  return writeFileAtomically(path, formatVti(field), Durability::Atomic);
}

}  // namespace hf

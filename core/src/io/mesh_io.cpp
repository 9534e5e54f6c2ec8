// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/mesh_io.h"

#include "hf/io/document_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "geometry/polygon_soup.h"
#include "hf/error_text.h"
#include "hf/file_extension.h"

namespace hf {
namespace {

constexpr std::string_view kDefaultGroup = "default";

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

/// Splits off the next whitespace-separated token of `rest`.
std::string_view nextToken(std::string_view& rest) {
  rest = trim(rest);
  std::size_t end = 0;
  while (end < rest.size() && !isBlank(rest[end])) ++end;
  const std::string_view token = rest.substr(0, end);
  rest.remove_prefix(end);
  return token;
}

bool parseDouble(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

bool parseIndex(std::string_view token, long long& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

Unexpected lineError(ErrorCode code, const std::filesystem::path& path, std::size_t line,
                     const std::string& what) {
  return makeError(code, printable(path) + ":" + std::to_string(line) + ": " + what);
}

// === OBJ

/// A triangle as read: 0-based vertex references, range-checked once all vertices are known.
struct ObjFace {
  std::array<long long, 3> corners;  ///< 0-based; may be out of range
  std::size_t line;
  std::int32_t group;
};

/// What an OBJ read has gathered so far: vertices and groups in `mesh`, triangles in `faces`
/// until every vertex is known.
struct ObjRead {
  explicit ObjRead(const std::filesystem::path& file) : path(file) {}
  const std::filesystem::path& path;
  TriangleMesh mesh;
  std::vector<ObjFace> faces;
  std::string currentGroup = std::string(kDefaultGroup);
  std::int32_t currentGroupIndex = -1;  ///< resolved lazily so unused names leave no empty group
  std::vector<long long> polygon;       ///< the face being read, reused across lines
};

/// `v x y z`: an optional w (or vertex colour) is ignored.
Expected<void> readObjVertex(ObjRead& read, std::string_view rest, std::size_t lineNumber) {
  Eigen::Vector3d p;
  for (int k = 0; k < 3; ++k) {
    const std::string_view token = nextToken(rest);
    if (token.empty()) {
      return lineError(ErrorCode::BadFormat, read.path, lineNumber, "vertex needs 3 coordinates");
    }
    if (!parseDouble(token, p[k])) {
      return lineError(ErrorCode::BadFormat, read.path, lineNumber,
                       "bad vertex coordinate '" + printable(token) + "'");
    }
  }
  if (!p.allFinite()) {
    return lineError(ErrorCode::BadMesh, read.path, lineNumber, "non-finite vertex coordinate");
  }
  read.mesh.vertices.push_back(p);
  return {};
}

/// The group of the next face, added to the mesh the first time a face uses it.
std::int32_t currentObjGroup(ObjRead& read) {
  if (read.currentGroupIndex < 0) {
    read.currentGroupIndex = read.mesh.groupIndex(read.currentGroup);
    if (read.currentGroupIndex < 0) {
      read.currentGroupIndex = static_cast<std::int32_t>(read.mesh.groupNames.size());
      read.mesh.groupNames.push_back(read.currentGroup);
    }
  }
  return read.currentGroupIndex;
}

/// `f v1 v2 v3 ...`: a polygon, fan-triangulated.
Expected<void> readObjFace(ObjRead& read, std::string_view rest, std::size_t lineNumber) {
  std::vector<long long>& polygon = read.polygon;
  polygon.clear();
  for (std::string_view token = nextToken(rest); !token.empty(); token = nextToken(rest)) {
    // v, v/vt, v//vn or v/vt/vn: only the position index matters here.
    const std::string_view position = token.substr(0, token.find('/'));
    long long index = 0;
    if (!parseIndex(position, index) || index == 0) {
      return lineError(ErrorCode::BadFormat, read.path, lineNumber,
                       "bad face vertex '" + printable(token) + "'");
    }
    // Negative indices count back from the latest vertex.
    const long long resolved =
        index > 0 ? index - 1 : static_cast<long long>(read.mesh.vertices.size()) + index;
    if (resolved < 0) {
      return lineError(ErrorCode::BadMesh, read.path, lineNumber,
                       "vertex index " + std::to_string(index) + " out of range");
    }
    polygon.push_back(resolved);
  }
  if (polygon.size() < 3) {
    return lineError(ErrorCode::BadFormat, read.path, lineNumber, "face needs at least 3 vertices");
  }
  const std::int32_t group = currentObjGroup(read);
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {  // fan triangulation
    read.faces.push_back({{polygon[0], polygon[k], polygon[k + 1]}, lineNumber, group});
  }
  return {};
}

/// One line of an OBJ file.
Expected<void> readObjLine(ObjRead& read, std::string_view rest, std::size_t lineNumber) {
  if (const auto hash = rest.find('#'); hash != std::string_view::npos) {
    rest = rest.substr(0, hash);
  }
  const std::string_view keyword = nextToken(rest);
  if (keyword == "v") return readObjVertex(read, rest, lineNumber);
  if (keyword == "f") return readObjFace(read, rest, lineNumber);
  if (keyword == "g" || keyword == "o") {
    // A later `g` overrides an `o`, so `o` names the faces only when no `g` follows it.
    const std::string_view name = trim(rest);
    read.currentGroup = name.empty() ? std::string(kDefaultGroup) : std::string(name);
    read.currentGroupIndex = -1;
  }
  // vt, vn, vp, s, l, p, usemtl, mtllib and other records carry nothing a head needs.
  return {};
}

/// Moves the triangles into the mesh once every vertex is known, checking their indices.
Expected<TriangleMesh> finishObj(ObjRead& read) {
  TriangleMesh& mesh = read.mesh;
  const auto vertexCount = static_cast<long long>(mesh.vertices.size());
  mesh.faces.reserve(read.faces.size());
  mesh.groups.reserve(read.faces.size());
  for (const ObjFace& f : read.faces) {
    std::array<std::int32_t, 3> t{};
    for (std::size_t k = 0; k < 3; ++k) {
      if (f.corners[k] >= vertexCount) {
        return lineError(ErrorCode::BadMesh, read.path, f.line,
                         "vertex index " + std::to_string(f.corners[k] + 1) + " out of range (" +
                             std::to_string(vertexCount) + " vertices)");
      }
      t[k] = static_cast<std::int32_t>(f.corners[k]);
    }
    mesh.faces.push_back(t);
    mesh.groups.push_back(f.group);
  }
  return std::move(mesh);
}

Expected<TriangleMesh> readObj(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError(ErrorCode::FileNotFound, printable(path) + ": no such readable file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  ObjRead read(path);
  std::size_t lineNumber = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    const std::string_view line(text.data() + pos, eol - pos);
    pos = eol + 1;
    ++lineNumber;
    if (auto ok = readObjLine(read, line, lineNumber); !ok) return Unexpected{ok.error()};
  }
  return finishObj(read);
}

// === PLY, OFF, STL

// A header's counts are checked against the file's size before the reader sees them: a header
// may claim billions of elements, and a reader that reserves them allocates gigabytes for a
// file of a few bytes. Each element needs at least a few bytes of the file (ASCII: a digit and
// a separator per value; binary: the values' sizes), so a count the rest of the file cannot
// hold is a lie, refused in one line.

Unexpected headerLie(const std::filesystem::path& path, const std::string& claim, std::uintmax_t need,
                     std::uintmax_t have) {
  return makeError(ErrorCode::BadMesh, printable(path) + ": the header claims " + claim + ", which needs at least " +
                                           std::to_string(need) + " bytes, but the file has " +
                                           std::to_string(have) + " after its header");
}

/// Whitespace-separated tokens of an OFF header, `#` comments skipped, at most `count`.
std::vector<std::string> offHeaderTokens(const std::string& text, std::size_t count, std::size_t& end) {
  std::vector<std::string> tokens;
  std::size_t i = 0;
  while (i < text.size() && tokens.size() < count) {
    const char c = text[i];
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else {
      const std::size_t start = i;
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '#') ++i;
      tokens.emplace_back(text, start, i - start);
    }
  }
  end = i;
  return tokens;
}

/// Each ASCII OFF face line starts with its vertex count, which a reader allocates: a count the
/// line does not hold ("4000000000 0 1 2") is refused.
Expected<void> checkOffFaceSizes(const std::filesystem::path& path, long long vertices, long long faces,
                                 std::size_t headerEnd) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(headerEnd));
  std::string line;
  long long seen = 0;
  while (seen < vertices + faces && std::getline(in, line)) {
    std::string_view rest(line);
    if (const auto hash = rest.find('#'); hash != std::string_view::npos) rest = rest.substr(0, hash);
    const std::string_view first = nextToken(rest);
    if (first.empty()) continue;
    if (seen++ < vertices) continue;
    long long count = 0;
    if (!parseIndex(first, count)) return {};  // the reader says why
    long long held = 0;
    while (!nextToken(rest).empty()) ++held;
    if (count < 0 || count > held) {
      return makeError(ErrorCode::BadMesh, printable(path) + ": face " + std::to_string(seen - vertices - 1) +
                                               " claims " + std::to_string(count) + " vertices but its line holds " +
                                               std::to_string(held));
    }
  }
  return {};
}

Expected<void> checkOffHeader(const std::filesystem::path& path, const std::string& head, std::uintmax_t size) {
  std::size_t end = 0;
  std::vector<std::string> tokens = offHeaderTokens(head, 6, end);
  if (tokens.empty() || tokens[0].find("OFF") == std::string::npos) return {};  // the reader says why
  std::size_t next = 1;
  if (tokens[0].front() == 'n' && next < tokens.size()) ++next;  // nOFF: the dimension
  if (next < tokens.size() && tokens[next] == "BINARY") return {};
  long long counts[2] = {0, 0};
  for (long long& c : counts) {
    if (next >= tokens.size() || !parseIndex(tokens[next], c)) return {};
    ++next;
  }
  if (counts[0] < 0 || counts[1] < 0) {
    return makeError(ErrorCode::BadMesh, printable(path) + ": the header's vertex and face counts must not be negative");
  }
  // ASCII: "0 0 0" and a separator per vertex; a face at least its count and a separator.
  const auto need = 6.0 * static_cast<double>(counts[0]) + 2.0 * static_cast<double>(counts[1]);
  const std::uintmax_t have = size > end ? size - end : 0;
  if (need > static_cast<double>(have)) {
    return headerLie(path, std::to_string(counts[0]) + " vertices and " + std::to_string(counts[1]) + " faces",
                     static_cast<std::uintmax_t>(std::min(need, 1e19)), have);
  }
  return checkOffFaceSizes(path, counts[0], counts[1], end);
}

/// Bytes of one binary PLY scalar type, 0 when unknown.
std::size_t plyTypeSize(std::string_view type) {
  for (const auto& [name, bytes] : std::initializer_list<std::pair<std::string_view, std::size_t>>{
           {"char", 1}, {"uchar", 1}, {"int8", 1}, {"uint8", 1}, {"short", 2}, {"ushort", 2},
           {"int16", 2}, {"uint16", 2}, {"int", 4}, {"uint", 4}, {"int32", 4}, {"uint32", 4},
           {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}}) {
    if (type == name) return bytes;
  }
  return 0;
}

Expected<void> checkPlyHeader(const std::filesystem::path& path, const std::string& head, std::uintmax_t size) {
  const std::size_t endHeader = head.find("end_header");
  if (head.rfind("ply", 0) != 0 || endHeader == std::string::npos) return {};  // the reader says why
  const std::size_t bodyStart = head.find('\n', endHeader);
  const std::uintmax_t have = bodyStart == std::string::npos || size <= bodyStart + 1 ? 0 : size - bodyStart - 1;
  bool ascii = true;
  double need = 0.0;
  double elementCount = 0.0, elementBytes = 0.0;
  std::string claim;
  std::string_view rest(head.data(), endHeader);
  while (!rest.empty()) {
    const std::size_t eol = rest.find('\n');
    std::string_view line = rest.substr(0, eol);
    rest.remove_prefix(eol == std::string_view::npos ? rest.size() : eol + 1);
    const std::string_view keyword = nextToken(line);
    if (keyword == "format") {
      ascii = nextToken(line) == "ascii";
    } else if (keyword == "element") {
      need += elementCount * elementBytes;
      const std::string_view name = nextToken(line);
      long long count = 0;
      if (!parseIndex(nextToken(line), count)) return {};
      if (count < 0) return makeError(ErrorCode::BadMesh, printable(path) + ": the header's element counts must not be negative");
      elementCount = static_cast<double>(count);
      elementBytes = 0.0;
      claim += (claim.empty() ? "" : " and ") + std::to_string(count) + " " + printable(name);
    } else if (keyword == "property") {
      std::string_view type = nextToken(line);
      if (type == "list") type = nextToken(line);  // the count's type; the list may be empty
      const std::size_t bytes = plyTypeSize(type);
      if (bytes == 0) return {};  // the reader says why
      elementBytes += ascii ? 2.0 : static_cast<double>(bytes);
    }
  }
  need += elementCount * elementBytes;
  if (need > static_cast<double>(have)) {
    return headerLie(path, claim + " elements", static_cast<std::uintmax_t>(std::min(need, 1e19)), have);
  }
  return {};
}

/// A binary STL is exactly 84 bytes and 50 per triangle, and its header's count says how many:
/// one that claims fewer triangles than it holds would be read short without a word.
Expected<void> checkStlHeader(const std::filesystem::path& path, const std::string& head, std::uintmax_t size) {
  if (head.size() < 84) {
    if (head.find("solid") != std::string::npos) return {};  // ASCII: the reader checks it
    return makeError(ErrorCode::BadMesh, printable(path) + ": too short for a binary STL (" + std::to_string(size) +
                                             " bytes, at least 84)");
  }
  std::uint32_t claimed = 0;
  for (int b = 3; b >= 0; --b) {
    claimed = (claimed << 8) | static_cast<unsigned char>(head[80 + static_cast<std::size_t>(b)]);
  }
  const std::uintmax_t expected = 84 + 50 * static_cast<std::uintmax_t>(claimed);
  if (expected == size) return {};
  std::size_t first = 0;
  while (first < head.size() && std::isspace(static_cast<unsigned char>(head[first]))) ++first;
  if (head.compare(first, 5, "solid") == 0) return {};  // ASCII: the reader checks it
  return makeError(ErrorCode::BadMesh,
                   printable(path) + ": the binary STL header claims " + std::to_string(claimed) +
                       " triangles (84 + 50 x " + std::to_string(claimed) + " = " + std::to_string(expected) +
                       " bytes) but the file has " + std::to_string(size) + " bytes");
}

Expected<void> checkSoupHeader(const std::filesystem::path& path, const std::string& ext) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return {};  // the reader says why
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  if (ext == ".off") return checkOffHeader(path, head, size);
  if (ext == ".ply") return checkPlyHeader(path, head, size);
  if (ext == ".stl") return checkStlHeader(path, head, size);
  return {};
}

Expected<TriangleMesh> readSoup(const std::filesystem::path& path) {
  if (auto ok = checkSoupHeader(path, lowerExtension(path)); !ok) return Unexpected{ok.error()};
  auto soup = detail::readPolygonSoup(path);
  if (!soup) return Unexpected{soup.error()};
  TriangleMesh mesh;
  mesh.vertices = std::move(soup->points);
  const std::size_t vertexCount = mesh.vertices.size();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite()) {
      return makeError(ErrorCode::BadMesh,
                       printable(path) + ": vertex " + std::to_string(i) + " is not finite");
    }
  }
  for (std::size_t p = 0; p < soup->polygons.size(); ++p) {
    const auto& polygon = soup->polygons[p];
    if (polygon.size() < 3) {
      return makeError(ErrorCode::BadMesh, printable(path) + ": polygon " + std::to_string(p) +
                                               " has fewer than 3 vertices");
    }
    for (const std::size_t v : polygon) {
      if (v >= vertexCount) {
        return makeError(ErrorCode::BadMesh, printable(path) + ": polygon " + std::to_string(p) +
                                                 " has vertex index " + std::to_string(v) +
                                                 " out of range (" + std::to_string(vertexCount) +
                                                 " vertices)");
      }
    }
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      mesh.faces.push_back({static_cast<std::int32_t>(polygon[0]),
                            static_cast<std::int32_t>(polygon[k]),
                            static_cast<std::int32_t>(polygon[k + 1])});
    }
  }
  mesh.groupNames = {std::string(kDefaultGroup)};
  mesh.groups.assign(mesh.faces.size(), 0);
  return mesh;
}

// === Writing

void appendNumber(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);  // shortest exact
  out.append(buffer, result.ptr);
}

std::string shortNumber(double value) {
  std::string out;
  appendNumber(out, value);
  return out;
}

}  // namespace

Expected<TriangleMesh> readMesh(const std::filesystem::path& path, double scale) {
  if (!std::isfinite(scale) || scale <= 0.0) {
    return makeError(ErrorCode::BadParameter,
                     printable(path) + ": scale must be a positive number");
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return makeError(ErrorCode::FileNotFound, printable(path) + ": no such readable file");
  }
  const std::string ext = lowerExtension(path);
  auto mesh = ext == ".obj" ? readObj(path) : readSoup(path);
  if (!mesh) return mesh;
  if (mesh->faces.empty()) return makeError(ErrorCode::BadMesh, printable(path) + ": no faces");
  if (scale != 1.0) {
    for (auto& v : mesh->vertices) {
      v *= scale;
      if (!v.allFinite()) {
        return makeError(ErrorCode::BadMesh,
                         printable(path) + ": coordinates overflow when scaled");
      }
    }
  }
  // A head a kilometre across is a unit mistake, and coordinates near 1e300 overflow every
  // squared distance computed from them.
  constexpr double kMaxMeshCoordinate = 1000.0;
  for (std::size_t i = 0; i < mesh->vertices.size(); ++i) {
    if (!(mesh->vertices[i].cwiseAbs().maxCoeff() <= kMaxMeshCoordinate)) {
      return makeError(ErrorCode::BadMesh, printable(path) + ": vertex " + std::to_string(i + 1) +
                                               " lies more than 1000 m from the origin (after head.scale " +
                                               shortNumber(scale) + ")");
    }
  }
  return mesh;
}

Expected<void> writeObjMesh(const TriangleMesh& mesh, const std::filesystem::path& path) {
  const std::size_t faceCount = mesh.faces.size();
  if (!mesh.groups.empty() && mesh.groups.size() != faceCount) {
    return makeError(ErrorCode::BadMesh, printable(path) + ": mesh has " +
                                             std::to_string(mesh.groups.size()) +
                                             " group entries for " + std::to_string(faceCount) +
                                             " faces");
  }
  const std::size_t groupCount = std::max<std::size_t>(mesh.groupNames.size(), 1);
  for (const std::int32_t g : mesh.groups) {
    if (g < 0 || static_cast<std::size_t>(g) >= groupCount) {
      return makeError(ErrorCode::BadMesh,
                       printable(path) + ": face group " + std::to_string(g) + " has no name");
    }
  }
  const auto vertexCount = static_cast<std::int64_t>(mesh.vertices.size());
  for (const auto& t : mesh.faces) {
    for (const std::int32_t v : t) {
      if (v < 0 || v >= vertexCount) {
        return makeError(ErrorCode::BadMesh, printable(path) + ": vertex index " +
                                                 std::to_string(v) + " out of range");
      }
    }
  }

  std::string out;
  out.reserve(mesh.vertices.size() * 40 + faceCount * 24);
  out += "# HairFlow mesh: metres, +Y up, face toward +Z\n";
  for (const auto& v : mesh.vertices) {
    out += "v ";
    appendNumber(out, v.x());
    out += ' ';
    appendNumber(out, v.y());
    out += ' ';
    appendNumber(out, v.z());
    out += '\n';
  }
  // One `g` record per group, in group order; faces keep their relative order within a group.
  for (std::size_t g = 0; g < groupCount; ++g) {
    bool any = false;
    for (std::size_t f = 0; f < faceCount; ++f) {
      const std::size_t group = mesh.groups.empty() ? 0 : static_cast<std::size_t>(mesh.groups[f]);
      if (group != g) continue;
      if (!any) {
        std::string name = g < mesh.groupNames.size() && !mesh.groupNames[g].empty()
                               ? mesh.groupNames[g]
                               : std::string(kDefaultGroup);
        // Characters that would end the record or start a comment cannot survive a re-read.
        std::replace_if(
            name.begin(), name.end(), [](char c) { return c == '\n' || c == '\r' || c == '#'; },
            '_');
        out += "g " + name + "\n";
        any = true;
      }
      const auto& t = mesh.faces[f];
      out += "f " + std::to_string(t[0] + 1) + ' ' + std::to_string(t[1] + 1) + ' ' +
             std::to_string(t[2] + 1) + '\n';
    }
  }
  return writeFileAtomically(path, out);
}

}  // namespace hf

// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/mesh_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "hf/geometry/mannequin.h"
#include "hf/io/head_io.h"
#include "support/builders.h"
#include "support/temp_dir.h"

namespace hf {
namespace {

namespace fs = std::filesystem;

constexpr double kTolerance = 1e-12;

using test::TempDir;

std::size_t groupSize(const TriangleMesh& mesh, const std::string& name) {
  const int g = mesh.groupIndex(name);
  if (g < 0) return 0;
  return static_cast<std::size_t>(std::count(mesh.groups.begin(), mesh.groups.end(), g));
}

bool isClosed(const TriangleMesh& mesh) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> edges;
  for (const auto& t : mesh.faces) {
    for (int k = 0; k < 3; ++k) ++edges[std::minmax(t[k], t[(k + 1) % 3])];
  }
  return std::all_of(edges.begin(), edges.end(), [](const auto& e) { return e.second == 2; });
}

const char* const kCubeOff =
    "OFF\n8 6 0\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

// === OBJ

TEST(MeshIo, ReadsObjFaceFormsNegativeIndicesGroupsCommentsAndCrlf) {
  const TempDir dir;
  const fs::path path = dir.file("forms.obj",
                                 "# a comment line\r\n"
                                 "mtllib forms.mtl\r\n"
                                 "v 0 0 0\r\n"
                                 "v 1 0 0   # trailing comment\r\n"
                                 "v 1 1 0\r\n"
                                 "v 0 1 0\r\n"
                                 "vt 0 0\r\nvt 1 0\r\nvt 1 1\r\n"
                                 "vn 0 0 1\r\n"
                                 "f 1 2 3\r\n"             // default group
                                 "g skin\r\n"
                                 "usemtl m\r\n"
                                 "s off\r\n"
                                 "f 1/1 2/2 3/3\r\n"
                                 "f 1//1 3//1 4//1\r\n"
                                 "g scalp\r\n"
                                 "f 1/1/1 2/2/1 3/3/1 4/1/1\r\n"  // quad: 2 triangles
                                 "f -4 -3 -2\r\n"          // relative: vertices 1 2 3
                                 "\r\n");
  const auto mesh = readMesh(path);
  ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
  EXPECT_EQ(mesh->vertexCount(), 4u);
  ASSERT_EQ(mesh->faceCount(), 6u);
  EXPECT_EQ(mesh->groupNames, (std::vector<std::string>{"default", "skin", "scalp"}));
  EXPECT_EQ(mesh->groups, (std::vector<std::int32_t>{0, 1, 1, 2, 2, 2}));
  const std::vector<std::array<std::int32_t, 3>> expected = {
      {0, 1, 2}, {0, 1, 2}, {0, 2, 3}, {0, 1, 2}, {0, 2, 3}, {0, 1, 2}};
  EXPECT_EQ(mesh->faces, expected);
  EXPECT_NEAR(mesh->vertices[2].x(), 1.0, kTolerance);
  EXPECT_NEAR(mesh->vertices[2].y(), 1.0, kTolerance);
}

TEST(MeshIo, FanTriangulatesPolygons) {
  const TempDir dir;
  const fs::path path = dir.file(
      "pentagon.obj", "v 0 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 1.5 0\nv -0.5 1 0\nf 1 2 3 4 5\n");
  const auto mesh = readMesh(path);
  ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
  const std::vector<std::array<std::int32_t, 3>> expected = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
  EXPECT_EQ(mesh->faces, expected);
  EXPECT_EQ(mesh->groupNames, std::vector<std::string>{"default"});
}

TEST(MeshIo, ObjObjectNamesGroupsUnlessAGroupFollows) {
  const TempDir dir;
  const fs::path path = dir.file("objects.obj",
                                 "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                 "o head\nf 1 2 3\n"
                                 "o hat\ng brim\nf 1 3 2\n"
                                 "g head\nf 2 3 1\n");
  const auto mesh = readMesh(path);
  ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
  EXPECT_EQ(mesh->groupNames, (std::vector<std::string>{"head", "brim"}));
  EXPECT_EQ(mesh->groups, (std::vector<std::int32_t>{0, 1, 0}));
}

TEST(MeshIo, ScaleMultipliesCoordinates) {
  const TempDir dir;
  const fs::path path = dir.file("mm.obj", "v 10 20 30\nv 40 0 0\nv 0 50 0\nf 1 2 3\n");
  const auto mesh = readMesh(path, 0.001);
  ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
  EXPECT_NEAR(mesh->vertices[0].x(), 0.010, kTolerance);
  EXPECT_NEAR(mesh->vertices[0].y(), 0.020, kTolerance);
  EXPECT_NEAR(mesh->vertices[0].z(), 0.030, kTolerance);
  EXPECT_NEAR(mesh->vertices[2].y(), 0.050, kTolerance);
}

TEST(MeshIo, ExtensionIsCaseInsensitive) {
  const TempDir dir;
  const auto obj = readMesh(dir.file("upper.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  ASSERT_TRUE(obj.has_value()) << obj.error().message;
  const auto off = readMesh(dir.file("cube.OFF", kCubeOff));
  ASSERT_TRUE(off.has_value()) << off.error().message;
  EXPECT_EQ(off->faceCount(), 12u);
}

// === Errors

TEST(MeshIo, MissingFileIsFileNotFound) {
  const TempDir dir;
  for (const char* name : {"missing.obj", "missing.ply", "missing.stl"}) {
    const auto mesh = readMesh(dir.path() / name);
    ASSERT_FALSE(mesh.has_value());
    EXPECT_EQ(mesh.error().code, ErrorCode::FileNotFound);
    EXPECT_NE(mesh.error().message.find(name), std::string::npos) << mesh.error().message;
  }
  const auto folder = readMesh(dir.path());
  ASSERT_FALSE(folder.has_value());
  EXPECT_EQ(folder.error().code, ErrorCode::FileNotFound);
}

TEST(MeshIo, MalformedObjRecordsAreBadFormatWithTheLineNumber) {
  const TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"v 0 0 0\nv 1 0 0\nv 0 1\nf 1 2 3\n", ":3:"},           // too few coordinates
      {"v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n", ":2:"},      // not a number
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2\n", ":5:"},         // too few corners
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x/1\n", ":4:"},       // not an index
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\r\nf 0 1 2\r\n", ":4:"},     // OBJ indices start at 1
  };
  for (const auto& [text, where] : cases) {
    const fs::path path = dir.file("bad.obj", text);
    const auto mesh = readMesh(path);
    ASSERT_FALSE(mesh.has_value()) << text;
    EXPECT_EQ(mesh.error().code, ErrorCode::BadFormat) << text;
    EXPECT_NE(mesh.error().message.find("bad.obj" + where), std::string::npos)
        << mesh.error().message;
  }
}

TEST(MeshIo, UnusableMeshesAreBadMesh) {
  const TempDir dir;
  const std::vector<std::string> cases = {
      "v 0 0 0\nv 1 0 0\nv 0 1 0\n",                    // no faces
      "# nothing at all\n",                             // empty
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",           // index past the end
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n",        // relative index before the start
      "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n",         // not finite
      "v 0 0 0\nv 1 0 inf\nv 0 1 0\nf 1 2 3\n",         // not finite
  };
  for (const auto& text : cases) {
    const auto mesh = readMesh(dir.file("unusable.obj", text));
    ASSERT_FALSE(mesh.has_value()) << text;
    EXPECT_EQ(mesh.error().code, ErrorCode::BadMesh) << text;
    EXPECT_NE(mesh.error().message.find("unusable.obj"), std::string::npos);
  }
  const auto range = readMesh(dir.file("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"));
  ASSERT_FALSE(range.has_value());
  EXPECT_NE(range.error().message.find("range.obj:4:"), std::string::npos)
      << range.error().message;
  const auto offRange =
      readMesh(dir.file("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"));
  ASSERT_FALSE(offRange.has_value());
  EXPECT_NE(offRange.error().code, ErrorCode::FileNotFound);
}

TEST(MeshIo, UnknownExtensionAndGarbageAreBadFormat) {
  const TempDir dir;
  const auto unknown = readMesh(dir.file("head.fbx", "binary stuff"));
  ASSERT_FALSE(unknown.has_value());
  EXPECT_EQ(unknown.error().code, ErrorCode::BadFormat);
  const auto garbage = readMesh(dir.file("garbage.off", "this is not an OFF file\n"));
  ASSERT_FALSE(garbage.has_value());
  EXPECT_EQ(garbage.error().code, ErrorCode::BadFormat);
  EXPECT_NE(garbage.error().message.find("garbage.off"), std::string::npos);
}

// === Issue 8, section 6: headers that lie, names that break lines

/// A binary STL of `triangles` copies of one triangle whose header claims `claimed`.
std::string binaryStl(std::uint32_t triangles, std::uint32_t claimed) {
  std::string out(80, ' ');
  for (int b = 0; b < 4; ++b) out += static_cast<char>((claimed >> (8 * b)) & 0xff);
  const float values[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  for (std::uint32_t t = 0; t < triangles; ++t) {
    out.append(reinterpret_cast<const char*>(values), sizeof(values));
    out += std::string(2, '\0');
  }
  return out;
}

TEST(MeshIo, MemoryOffHeaderClaimingBillionsOfVerticesIsRefusedBeforeAllocating) {
  const TempDir dir;
  const auto mesh = readMesh(dir.file("lying.off", "OFF\n3000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  ASSERT_FALSE(mesh.has_value());
  EXPECT_EQ(mesh.error().code, ErrorCode::BadMesh);
  EXPECT_NE(mesh.error().message.find("lying.off: the header claims 3000000000 vertices and 1 faces"),
            std::string::npos)
      << mesh.error().message;
  const auto negative = readMesh(dir.file("negative.off", "OFF\n-3 1 0\n"));
  ASSERT_FALSE(negative.has_value());
  EXPECT_NE(negative.error().message.find("must not be negative"), std::string::npos) << negative.error().message;
  const auto face = readMesh(dir.file("face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"));
  ASSERT_FALSE(face.has_value());
  EXPECT_NE(face.error().message.find("face.off: face 0 claims 4000000000 vertices but its line holds 3"),
            std::string::npos)
      << face.error().message;
  // An honest header still reads.
  const auto cube = readMesh(dir.file("cube.off", kCubeOff));
  ASSERT_TRUE(cube.has_value()) << cube.error().message;
  EXPECT_EQ(cube->faces.size(), 12u);
}

TEST(MeshIo, MemoryPlyHeaderClaimingMoreThanTheFileHoldsIsRefused) {
  const TempDir dir;
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const auto mesh = readMesh(dir.file("lying.ply", header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  ASSERT_FALSE(mesh.has_value());
  EXPECT_EQ(mesh.error().code, ErrorCode::BadMesh);
  EXPECT_NE(mesh.error().message.find("the header claims 4000000000 vertex and 1 face elements"), std::string::npos)
      << mesh.error().message;
  std::string honest = header;
  honest.replace(honest.find("4000000000"), 10, "3");
  const auto read = readMesh(dir.file("honest.ply", honest + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  ASSERT_TRUE(read.has_value()) << read.error().message;
  EXPECT_EQ(read->faces.size(), 1u);
}

TEST(MeshIo, BinaryStlHeaderClaimingFewerTrianglesThanItHoldsIsAnError) {
  const TempDir dir;
  const auto fewer = readMesh(dir.file("fewer.stl", binaryStl(2, 1)));
  ASSERT_FALSE(fewer.has_value());
  EXPECT_EQ(fewer.error().code, ErrorCode::BadMesh);
  EXPECT_NE(fewer.error().message.find("fewer.stl: the binary STL header claims 1 triangles (84 + 50 x 1 = 134 "
                                       "bytes) but the file has 184 bytes"),
            std::string::npos)
      << fewer.error().message;
  const auto more = readMesh(dir.file("more.stl", binaryStl(1, 1000000000)));
  ASSERT_FALSE(more.has_value());
  EXPECT_NE(more.error().message.find("claims 1000000000 triangles"), std::string::npos) << more.error().message;
  const auto exact = readMesh(dir.file("exact.stl", binaryStl(2, 2)));
  ASSERT_TRUE(exact.has_value()) << exact.error().message;
  EXPECT_EQ(exact->faces.size(), 2u);
}

TEST(MeshIo, UndefinedBehaviourVerticesFarFromTheOriginAreRefused) {
  // Coordinates of 1e300 overflowed every squared distance, and with a grid around a small scalp
  // they made face-to-cell index casts overflow.
  const TempDir dir;
  const auto far = readMesh(dir.file("far.obj", "v 0 0 0\nv 1 0 0\nv 0 1e300 0\nf 1 2 3\n"));
  ASSERT_FALSE(far.has_value());
  EXPECT_EQ(far.error().message, (dir.path() / "far.obj").string() +
                                     ": vertex 3 lies more than 1000 m from the origin (after head.scale 1)");
  const auto scaled = readMesh(dir.file("mm.obj", "v 0 0 0\nv 100 0 0\nv 0 100 0\nf 1 2 3\n"), 100.0);
  ASSERT_FALSE(scaled.has_value());
  EXPECT_NE(scaled.error().message.find("(after head.scale 100)"), std::string::npos) << scaled.error().message;
  EXPECT_TRUE(readMesh(dir.file("mm.obj", "v 0 0 0\nv 100 0 0\nv 0 100 0\nf 1 2 3\n"), 0.001).has_value());
}

TEST(MeshIo, MessageNewlineInMeshFileNameStaysOnOneLine) {
  const TempDir dir;
  const auto mesh = readMesh(dir.file("bad\nname.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"));
  ASSERT_FALSE(mesh.has_value());
  EXPECT_EQ(mesh.error().message.find('\n'), std::string::npos) << mesh.error().message;
  EXPECT_NE(mesh.error().message.find("bad\\nname.obj:4:"), std::string::npos) << mesh.error().message;
  const auto missing = readMesh(dir.path() / "no\rsuch\x01.off");
  ASSERT_FALSE(missing.has_value());
  EXPECT_NE(missing.error().message.find("no\\rsuch\\x01.off"), std::string::npos) << missing.error().message;
  HeadSpec spec;
  spec.mesh = "line\nbreak.obj";
  const auto head = loadHead(spec, dir.path());
  ASSERT_FALSE(head.has_value());
  EXPECT_EQ(head.error().message.find('\n'), std::string::npos) << head.error().message;
}

TEST(MeshIo, RejectsNonPositiveScale) {
  const TempDir dir;
  const fs::path path = dir.file("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_FALSE(readMesh(path, 0.0).has_value());
  EXPECT_FALSE(readMesh(path, -1.0).has_value());
}

// === PLY, OFF, STL

TEST(MeshIo, ReadsOffPolygonsFanTriangulated) {
  const TempDir dir;
  const auto mesh = readMesh(dir.file("cube.off", kCubeOff), 2.0);
  ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
  EXPECT_EQ(mesh->vertexCount(), 8u);
  EXPECT_EQ(mesh->faceCount(), 12u);
  EXPECT_EQ(mesh->groupNames, std::vector<std::string>{"default"});
  EXPECT_EQ(groupSize(*mesh, "default"), 12u);
  EXPECT_TRUE(isClosed(*mesh));
  EXPECT_NEAR(mesh->signedVolume(), 8.0, kTolerance);
  EXPECT_NEAR(mesh->bounds().max.z(), 2.0, kTolerance);
}

TEST(MeshIo, ReadsAsciiPly) {
  const TempDir dir;
  const fs::path path = dir.file("tet.ply",
                                 "ply\nformat ascii 1.0\ncomment a tetrahedron\n"
                                 "element vertex 4\nproperty float x\nproperty float y\n"
                                 "property float z\nelement face 4\n"
                                 "property list uchar int vertex_indices\nend_header\n"
                                 "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                 "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  const auto mesh = readMesh(path);
  ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
  EXPECT_EQ(mesh->vertexCount(), 4u);
  EXPECT_EQ(mesh->faceCount(), 4u);
  EXPECT_TRUE(isClosed(*mesh));
  EXPECT_NEAR(mesh->signedVolume(), 1.0 / 6.0, kTolerance);
}

TEST(MeshIo, ReadsBinaryPly) {
  const TempDir dir;
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  const float coords[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  bytes.append(reinterpret_cast<const char*>(coords), sizeof(coords));
  bytes.push_back(3);
  const std::int32_t ids[3] = {0, 1, 2};
  bytes.append(reinterpret_cast<const char*>(ids), sizeof(ids));
  const auto mesh = readMesh(dir.file("tri.ply", bytes));
  ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
  EXPECT_EQ(mesh->vertexCount(), 3u);
  ASSERT_EQ(mesh->faceCount(), 1u);
  EXPECT_NEAR(mesh->vertices[1].x(), 1.0, kTolerance);
}

TEST(MeshIo, ReadsAsciiStlSharingRepeatedPoints) {
  const TempDir dir;
  const Eigen::Vector3d p[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int tris[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string text = "solid tet\n";
  for (const auto& t : tris) {
    text += " facet normal 0 0 0\n  outer loop\n";
    for (const int v : t) {
      text += "   vertex " + std::to_string(p[v].x()) + " " + std::to_string(p[v].y()) + " " +
              std::to_string(p[v].z()) + "\n";
    }
    text += "  endloop\n endfacet\n";
  }
  text += "endsolid tet\n";
  const auto mesh = readMesh(dir.file("tet.stl", text));
  ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
  EXPECT_EQ(mesh->vertexCount(), 4u);
  EXPECT_EQ(mesh->faceCount(), 4u);
  EXPECT_TRUE(isClosed(*mesh));
  EXPECT_NEAR(mesh->signedVolume(), 1.0 / 6.0, kTolerance);
}

TEST(MeshIo, ReadsBinaryStl) {
  const TempDir dir;
  std::string bytes(80, ' ');
  const std::uint32_t count = 2;
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  const float tris[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0},
                             {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 0}};
  for (const auto& t : tris) {
    bytes.append(reinterpret_cast<const char*>(t), sizeof(t));
    bytes.append(2, '\0');  // attribute byte count
  }
  const auto mesh = readMesh(dir.file("quad.stl", bytes));
  ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
  EXPECT_EQ(mesh->faceCount(), 2u);
  EXPECT_EQ(mesh->vertexCount(), 4u);
}

// === Writing

TEST(MeshIo, WriteObjRoundTripsTheMannequinExactly) {
  const TempDir dir;
  const TriangleMesh mesh = mannequinHead();
  const fs::path path = dir.path() / "mannequin.obj";
  const auto written = writeObjMesh(mesh, path);
  ASSERT_TRUE(written.has_value()) << written.error().message;
  const auto read = readMesh(path);
  ASSERT_TRUE(read.has_value()) << read.error().message;
  ASSERT_EQ(read->vertexCount(), mesh.vertexCount());
  ASSERT_EQ(read->faceCount(), mesh.faceCount());
  EXPECT_EQ(read->groupNames, mesh.groupNames);
  EXPECT_EQ(groupSize(*read, "scalp"), groupSize(mesh, "scalp"));
  EXPECT_EQ(groupSize(*read, "skin"), groupSize(mesh, "skin"));
  double worst = 0.0;
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
    worst = std::max(worst, (read->vertices[v] - mesh.vertices[v]).cwiseAbs().maxCoeff());
  }
  EXPECT_NEAR(worst, 0.0, kTolerance);
  // Faces are written group by group; each group keeps its faces.
  std::multiset<std::pair<std::string, std::array<std::int32_t, 3>>> before;
  std::multiset<std::pair<std::string, std::array<std::int32_t, 3>>> after;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    before.insert({mesh.groupNames[static_cast<std::size_t>(mesh.groups[f])], mesh.faces[f]});
    after.insert({read->groupNames[static_cast<std::size_t>(read->groups[f])], read->faces[f]});
  }
  EXPECT_TRUE(before == after);
  EXPECT_NEAR(read->signedVolume(), mesh.signedVolume(), kTolerance);
}

TEST(MeshIo, WriteObjReplacesAtomicallyAndLeavesNoTempFiles) {
  const TempDir dir;
  const fs::path path = dir.file("out.obj", "old contents\n");
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.faces = {{0, 1, 2}};  // no groups: written as "default"
  ASSERT_TRUE(writeObjMesh(mesh, path).has_value());
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1u);
  const auto read = readMesh(path);
  ASSERT_TRUE(read.has_value()) << read.error().message;
  EXPECT_EQ(read->faceCount(), 1u);
  EXPECT_EQ(read->groupNames, std::vector<std::string>{"default"});
}

TEST(MeshIo, WriteObjIntoMissingFolderIsWriteFailed) {
  const TempDir dir;
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.faces = {{0, 1, 2}};
  mesh.groups = {0};
  mesh.groupNames = {"default"};
  const auto written = writeObjMesh(mesh, dir.path() / "no" / "such" / "folder" / "out.obj");
  ASSERT_FALSE(written.has_value());
  EXPECT_EQ(written.error().code, ErrorCode::WriteFailed);
}

TEST(MeshIo, WriteObjRejectsBrokenMeshes) {
  const TempDir dir;
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.faces = {{0, 1, 3}};
  const auto written = writeObjMesh(mesh, dir.path() / "broken.obj");
  ASSERT_FALSE(written.has_value());
  EXPECT_EQ(written.error().code, ErrorCode::BadMesh);
  EXPECT_FALSE(fs::exists(dir.path() / "broken.obj"));
}

// === The shared real heads

TEST(MeshIo, RealHeadClosedLpsHeadReadsWithItsScalpGroup) {
  HF_REQUIRE_SHARED_HEADS();
  const fs::path path = test::sharedHead("lps_head.obj");
  const auto mesh = readMesh(path);
  ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
  EXPECT_EQ(mesh->faceCount(), 17684u);
  EXPECT_EQ(groupSize(*mesh, "scalp"), 784u);
  EXPECT_EQ(groupSize(*mesh, "skin"), 17684u - 784u);
  EXPECT_TRUE(isClosed(*mesh));
  EXPECT_GT(mesh->signedVolume(), 0.0);
}

TEST(MeshIo, RealHeadOpenPonytailHeadReadsWithItsScalpGroup) {
  HF_REQUIRE_SHARED_HEADS();
  const fs::path path = test::sharedHead("ponytail_head.obj");
  const auto mesh = readMesh(path);
  ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
  EXPECT_EQ(mesh->faceCount(), 8320u);
  EXPECT_EQ(groupSize(*mesh, "scalp"), 512u);
  EXPECT_FALSE(isClosed(*mesh));
}

// === loadHead (hf/io/head_io.h)

TEST(MeshIoLoadHead, EmptySpecGivesTheMannequinWithItsScalpGroup) {
  const auto head = loadHead(HeadSpec{}, fs::path());
  ASSERT_TRUE(head.has_value()) << head.error().message;
  const TriangleMesh& mesh = (*head)->mesh();
  EXPECT_EQ(mesh.faceCount(), 20480u);
  EXPECT_EQ((*head)->scalpFaces().size(), groupSize(mesh, "scalp"));
}

TEST(MeshIoLoadHead, ResolvesRelativePathsAndAppliesScale) {
  const TempDir dir;
  ASSERT_TRUE(writeObjMesh(mannequinHead(), dir.path() / "head_mm.obj").has_value());
  HeadSpec spec;
  spec.mesh = "head_mm.obj";
  spec.scale = 2.0;
  const auto head = loadHead(spec, dir.path());
  ASSERT_TRUE(head.has_value()) << head.error().message;
  EXPECT_NEAR((*head)->mesh().bounds().min.y(), 0.0, kTolerance);
  EXPECT_NEAR((*head)->mesh().bounds().max.y(), 2.0 * mannequinHead().bounds().max.y(), 1e-9);
}

TEST(MeshIoLoadHead, AppendsASeparateScalpMesh) {
  const TempDir dir;
  // A closed head with no scalp group, and a scalp patch in its own file.
  dir.file("head.off", kCubeOff);
  dir.file("scalp.obj", "v 0 1.001 0\nv 1 1.001 0\nv 1 1.001 1\nv 0 1.001 1\nf 1 4 3 2\n");
  HeadSpec spec;
  spec.mesh = "head.off";
  spec.scale = 0.2;
  spec.scalp.mesh = "scalp.obj";
  const auto head = loadHead(spec, dir.path());
  ASSERT_TRUE(head.has_value()) << head.error().message;
  EXPECT_EQ((*head)->mesh().faceCount(), 14u);
  EXPECT_EQ((*head)->scalpFaces(), (std::vector<std::int32_t>{12, 13}));
  EXPECT_EQ(groupSize((*head)->mesh(), "scalp"), 2u);
  EXPECT_NEAR((*head)->scalpBounds().max.y(), 0.2 * 1.001, 1e-9);
}

TEST(MeshIoLoadHead, FallsBackToTheHairlineRule) {
  const TempDir dir;
  TriangleMesh sphere = test::sphereMesh(0.1, {0.0, 0.2, 0.0}, 3);
  ASSERT_TRUE(writeObjMesh(sphere, dir.path() / "sphere.obj").has_value());
  HeadSpec spec;
  spec.mesh = (dir.path() / "sphere.obj").string();  // absolute: baseDir is ignored
  const auto head = loadHead(spec, dir.path() / "elsewhere");
  ASSERT_TRUE(head.has_value()) << head.error().message;
  const auto expected = scalpFacesByRule(sphere, spec.scalp.rule);
  EXPECT_EQ((*head)->scalpFaces(), expected);
}

TEST(MeshIoLoadHead, ReportsTheKeyAtFault) {
  const TempDir dir;
  HeadSpec spec;
  spec.scale = 0.0;
  auto head = loadHead(spec, dir.path());
  ASSERT_FALSE(head.has_value());
  EXPECT_EQ(head.error().message, "head.scale: must be a positive number");

  spec = HeadSpec{};
  spec.mesh = "missing.obj";
  head = loadHead(spec, dir.path());
  ASSERT_FALSE(head.has_value());
  EXPECT_EQ(head.error().code, ErrorCode::FileNotFound);
  EXPECT_EQ(head.error().message.rfind("head.mesh: ", 0), 0u) << head.error().message;

  dir.file("head.off", kCubeOff);
  spec.mesh = "head.off";
  spec.scalp.mesh = "missing_scalp.obj";
  head = loadHead(spec, dir.path());
  ASSERT_FALSE(head.has_value());
  EXPECT_EQ(head.error().message.rfind("head.scalp.mesh: ", 0), 0u) << head.error().message;
}

TEST(MeshIoLoadHead, BrokenMeshesAreBadMesh) {
  const TempDir dir;
  // Every face is degenerate: the model cannot be built and says which file is at fault.
  dir.file("flat.obj", "g scalp\nv 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  HeadSpec spec;
  spec.mesh = "flat.obj";
  const auto head = loadHead(spec, dir.path());
  ASSERT_FALSE(head.has_value());
  EXPECT_EQ(head.error().code, ErrorCode::BadMesh);
  EXPECT_EQ(head.error().message.rfind("head.mesh: ", 0), 0u) << head.error().message;
  EXPECT_NE(head.error().message.find("flat.obj"), std::string::npos);
}

}  // namespace
}  // namespace hf

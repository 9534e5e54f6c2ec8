// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/vtk_convert.h"

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include "support/builders.h"

namespace {

constexpr double kFloatTolerance = 1e-6;  // points are stored as floats (metres)

hf::StrandSet twoStrands() {
  hf::StrandSet strands;
  strands.add({{0.0, 0.3, 0.0}, {0.0, 0.29, 0.01}, {0.0, 0.27, 0.02}}, 7, true,
              hf::StopReason::WeakField);
  strands.add({{0.01, 0.3, 0.0}, {0.01, 0.29, 0.01}, {0.01, 0.28, 0.02}, {0.01, 0.26, 0.03}}, 9,
              false, hf::StopReason::MemberLength);
  return strands;
}

}  // namespace

TEST(VtkConvert, StrandSetBecomesOnePolylinePerStrand) {
  const hf::StrandSet strands = twoStrands();
  const auto polyData = hf::widgets::toPolyData(strands);

  ASSERT_EQ(polyData->GetNumberOfPoints(), 7);
  ASSERT_EQ(polyData->GetNumberOfLines(), 2);
  EXPECT_EQ(polyData->GetNumberOfPolys(), 0);
  auto ids = vtkSmartPointer<vtkIdList>::New();
  polyData->GetLines()->GetCellAtId(1, ids);
  ASSERT_EQ(ids->GetNumberOfIds(), 4);
  for (vtkIdType k = 0; k < 4; ++k) EXPECT_EQ(ids->GetId(k), 3 + k);

  double p[3];
  polyData->GetPoint(4, p);
  EXPECT_NEAR(p[0], 0.01, kFloatTolerance);
  EXPECT_NEAR(p[1], 0.29, kFloatTolerance);
  EXPECT_NEAR(p[2], 0.01, kFloatTolerance);
}

TEST(VtkConvert, StrandArraysCarryWispMasterStopAndParameter) {
  const auto polyData = hf::widgets::toPolyData(twoStrands());

  auto* wisp = vtkIntArray::SafeDownCast(polyData->GetCellData()->GetArray("wisp"));
  auto* master = vtkUnsignedCharArray::SafeDownCast(polyData->GetCellData()->GetArray("master"));
  auto* stop = vtkUnsignedCharArray::SafeDownCast(polyData->GetCellData()->GetArray("stop"));
  auto* s = vtkFloatArray::SafeDownCast(polyData->GetPointData()->GetArray("s"));
  ASSERT_NE(wisp, nullptr);
  ASSERT_NE(master, nullptr);
  ASSERT_NE(stop, nullptr);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(wisp->GetValue(0), 7);
  EXPECT_EQ(wisp->GetValue(1), 9);
  EXPECT_EQ(master->GetValue(0), 1);
  EXPECT_EQ(master->GetValue(1), 0);
  EXPECT_EQ(stop->GetValue(0), static_cast<unsigned char>(hf::StopReason::WeakField));
  EXPECT_EQ(stop->GetValue(1), static_cast<unsigned char>(hf::StopReason::MemberLength));
  const float expected[] = {0.0f, 0.5f, 1.0f, 0.0f, 1.0f / 3.0f, 2.0f / 3.0f, 1.0f};
  ASSERT_EQ(s->GetNumberOfTuples(), 7);
  for (vtkIdType i = 0; i < 7; ++i) EXPECT_NEAR(s->GetValue(i), expected[i], kFloatTolerance);
}

TEST(VtkConvert, EmptyStrandSetGivesEmptyPolyData) {
  const auto polyData = hf::widgets::toPolyData(hf::StrandSet{});
  EXPECT_EQ(polyData->GetNumberOfPoints(), 0);
  EXPECT_EQ(polyData->GetNumberOfLines(), 0);
  EXPECT_NE(polyData->GetCellData()->GetArray("wisp"), nullptr);
}

TEST(VtkConvert, MeshBecomesTrianglesWithScalpFlagAndOutwardNormals) {
  const hf::TriangleMesh mesh = hf::test::sphereMesh(0.1, Eigen::Vector3d(0.0, 0.2, 0.0), 2);
  const std::vector<std::int32_t> scalpFaces = {0, 5, 17, -3, 100000};  // bad ids are ignored
  const auto polyData = hf::widgets::toPolyData(mesh, scalpFaces);

  ASSERT_EQ(polyData->GetNumberOfPoints(), static_cast<vtkIdType>(mesh.vertexCount()));
  ASSERT_EQ(polyData->GetNumberOfPolys(), static_cast<vtkIdType>(mesh.faceCount()));
  auto ids = vtkSmartPointer<vtkIdList>::New();
  polyData->GetPolys()->GetCellAtId(5, ids);
  ASSERT_EQ(ids->GetNumberOfIds(), 3);
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(ids->GetId(static_cast<vtkIdType>(c)), mesh.faces[5][c]);
  }

  auto* scalp = vtkUnsignedCharArray::SafeDownCast(polyData->GetCellData()->GetArray("scalp"));
  ASSERT_NE(scalp, nullptr);
  int flagged = 0;
  for (vtkIdType f = 0; f < scalp->GetNumberOfTuples(); ++f) flagged += scalp->GetValue(f);
  EXPECT_EQ(flagged, 3);
  EXPECT_EQ(scalp->GetValue(17), 1);
  EXPECT_EQ(scalp->GetValue(1), 0);

  vtkDataArray* normals = polyData->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  ASSERT_EQ(normals->GetNumberOfTuples(), polyData->GetNumberOfPoints());
  constexpr double kNormalTolerance = 1e-2;  // smooth normals of a coarse icosphere
  for (vtkIdType v = 0; v < normals->GetNumberOfTuples(); ++v) {
    const double* n = normals->GetTuple3(v);
    const Eigen::Vector3d normal(n[0], n[1], n[2]);
    const Eigen::Vector3d radial =
        (mesh.vertices[static_cast<std::size_t>(v)] - Eigen::Vector3d(0.0, 0.2, 0.0)).normalized();
    EXPECT_NEAR(normal.norm(), 1.0, kFloatTolerance);
    EXPECT_NEAR(normal.dot(radial), 1.0, kNormalTolerance);
  }
}

TEST(VtkConvert, PolylineBecomesOneLineCell) {
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 2, 0}};
  const auto polyData = hf::widgets::toPolyData(points);
  EXPECT_EQ(polyData->GetNumberOfPoints(), 4);
  ASSERT_EQ(polyData->GetNumberOfLines(), 1);
  auto ids = vtkSmartPointer<vtkIdList>::New();
  polyData->GetLines()->GetCellAtId(0, ids);
  EXPECT_EQ(ids->GetNumberOfIds(), 4);

  const auto single = hf::widgets::toPolyData(std::vector<Eigen::Vector3d>{{0, 0, 0}});
  EXPECT_EQ(single->GetNumberOfPoints(), 1);
  EXPECT_EQ(single->GetNumberOfLines(), 0);
}

TEST(VtkConvert, FieldBecomesImageDataWithMatchingNodes) {
  hf::VectorField field;
  field.grid.origin = Eigen::Vector3d(-0.1, 0.05, -0.2);
  field.grid.cell = 0.01;
  field.grid.dims = {3, 4, 5};
  const auto nodes = static_cast<std::size_t>(field.grid.nodeCount());
  field.vectors.assign(nodes, Eigen::Vector3f::Zero());
  field.constrained.assign(nodes, 0);
  field.hops.assign(nodes, hf::VectorField::kUnreached);
  field.curve.assign(nodes, -1);
  const auto node = static_cast<std::size_t>(field.grid.index(2, 1, 3));
  field.vectors[node] = Eigen::Vector3f(0.0f, 3.0f, 4.0f);
  field.constrained[node] = 1;
  field.hops[node] = 0;
  field.curve[node] = 2;

  const auto image = hf::widgets::toImageData(field);
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 3);
  EXPECT_EQ(dims[1], 4);
  EXPECT_EQ(dims[2], 5);
  EXPECT_NEAR(image->GetOrigin()[0], -0.1, kFloatTolerance);
  EXPECT_NEAR(image->GetOrigin()[2], -0.2, kFloatTolerance);
  EXPECT_NEAR(image->GetSpacing()[1], 0.01, kFloatTolerance);
  ASSERT_EQ(image->GetNumberOfPoints(), field.grid.nodeCount());

  int ijk[3] = {2, 1, 3};
  const vtkIdType id = image->ComputePointId(ijk);
  EXPECT_EQ(id, static_cast<vtkIdType>(node));
  double position[3];
  image->GetPoint(id, position);
  const Eigen::Vector3d expected = field.grid.position(2, 1, 3);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(position[c], expected[c], kFloatTolerance);

  auto* pointData = image->GetPointData();
  ASSERT_NE(pointData->GetVectors(), nullptr);
  EXPECT_STREQ(pointData->GetVectors()->GetName(), "vectors");
  EXPECT_NEAR(pointData->GetVectors()->GetTuple3(id)[1], 3.0, kFloatTolerance);
  EXPECT_NEAR(pointData->GetArray("magnitude")->GetTuple1(id), 5.0, kFloatTolerance);
  auto* constrained = vtkUnsignedCharArray::SafeDownCast(pointData->GetArray("constrained"));
  auto* hops = vtkIntArray::SafeDownCast(pointData->GetArray("hops"));
  auto* curve = vtkIntArray::SafeDownCast(pointData->GetArray("curve"));
  ASSERT_NE(constrained, nullptr);
  ASSERT_NE(hops, nullptr);
  ASSERT_NE(curve, nullptr);
  EXPECT_EQ(constrained->GetValue(id), 1);
  EXPECT_EQ(constrained->GetValue(0), 0);
  EXPECT_EQ(hops->GetValue(id), 0);
  EXPECT_EQ(hops->GetValue(0), hf::VectorField::kUnreached);
  EXPECT_EQ(curve->GetValue(id), 2);
  EXPECT_EQ(curve->GetValue(0), -1);
}

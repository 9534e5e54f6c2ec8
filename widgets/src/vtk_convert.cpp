// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/vtk_convert.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

#include "hf/assert.h"

namespace hf::widgets {

namespace {

vtkIdType toId(std::size_t n) { return static_cast<vtkIdType>(n); }

/// Float points, filled in one pass.
vtkSmartPointer<vtkPoints> floatPoints(const std::vector<Eigen::Vector3d>& points) {
  auto result = vtkSmartPointer<vtkPoints>::New();
  result->SetDataTypeToFloat();
  result->SetNumberOfPoints(toId(points.size()));
  auto* data = static_cast<float*>(result->GetVoidPointer(0));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f p = points[i].cast<float>();
    data[3 * i + 0] = p.x();
    data[3 * i + 1] = p.y();
    data[3 * i + 2] = p.z();
  }
  return result;
}

template <class Array>
vtkSmartPointer<Array> namedArray(const char* name, std::size_t tuples, int components = 1) {
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(toId(tuples));
  return array;
}

}  // namespace

vtkSmartPointer<vtkPolyData> toPolyData(const hf::StrandSet& strands) {
  const std::size_t nStrands = strands.strandCount();
  const std::size_t nPoints = strands.pointCount();
  HF_ASSERT(strands.offsets.back() == nPoints, "strand offsets must end at the point count");
  HF_ASSERT(strands.wisp.size() == nStrands && strands.master.size() == nStrands &&
                strands.stop.size() == nStrands,
            "per-strand arrays must have one entry per strand");

  auto offsets = namedArray<vtkIdTypeArray>("offsets", nStrands + 1);
  for (std::size_t i = 0; i <= nStrands; ++i) offsets->SetValue(toId(i), strands.offsets[i]);
  auto connectivity = namedArray<vtkIdTypeArray>("connectivity", nPoints);
  for (std::size_t i = 0; i < nPoints; ++i) connectivity->SetValue(toId(i), toId(i));
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  lines->SetData(offsets, connectivity);

  auto strand = namedArray<vtkIntArray>("strand", nStrands);
  auto wisp = namedArray<vtkIntArray>("wisp", nStrands);
  auto master = namedArray<vtkUnsignedCharArray>("master", nStrands);
  auto stop = namedArray<vtkUnsignedCharArray>("stop", nStrands);
  auto s = namedArray<vtkFloatArray>("s", nPoints);
  for (std::size_t i = 0; i < nStrands; ++i) {
    strand->SetValue(toId(i), static_cast<int>(i));
    wisp->SetValue(toId(i), strands.wisp[i]);
    master->SetValue(toId(i), strands.master[i]);
    stop->SetValue(toId(i), static_cast<unsigned char>(strands.stop[i]));
    const std::size_t n = strands.size(i);
    for (std::size_t k = 0; k < n; ++k) {
      s->SetValue(toId(strands.offsets[i] + k), static_cast<float>(StrandSet::parameter(k, n)));
    }
  }

  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(floatPoints(strands.points));
  polyData->SetLines(lines);
  polyData->GetCellData()->AddArray(strand);
  polyData->GetCellData()->AddArray(wisp);
  polyData->GetCellData()->AddArray(master);
  polyData->GetCellData()->AddArray(stop);
  polyData->GetPointData()->AddArray(s);
  return polyData;
}

vtkSmartPointer<vtkPolyData> toPolyData(const hf::TriangleMesh& mesh,
                                        const std::vector<std::int32_t>& scalpFaces) {
  const std::size_t nFaces = mesh.faceCount();
  const std::size_t nVertices = mesh.vertexCount();

  auto offsets = namedArray<vtkIdTypeArray>("offsets", nFaces + 1);
  auto connectivity = namedArray<vtkIdTypeArray>("connectivity", 3 * nFaces);
  // Smooth normals: the sum of the adjacent faces' cross products weights each face by its area.
  std::vector<Eigen::Vector3d> normalSums(nVertices, Eigen::Vector3d::Zero());
  for (std::size_t f = 0; f < nFaces; ++f) {
    const auto& face = mesh.faces[f];
    offsets->SetValue(toId(f), toId(3 * f));
    for (std::size_t c = 0; c < 3; ++c) connectivity->SetValue(toId(3 * f + c), face[c]);
    const auto a = static_cast<std::size_t>(face[0]);
    const auto b = static_cast<std::size_t>(face[1]);
    const auto c = static_cast<std::size_t>(face[2]);
    HF_ASSERT(a < nVertices && b < nVertices && c < nVertices, "face index out of range");
    const Eigen::Vector3d areaNormal =
        (mesh.vertices[b] - mesh.vertices[a]).cross(mesh.vertices[c] - mesh.vertices[a]);
    normalSums[a] += areaNormal;
    normalSums[b] += areaNormal;
    normalSums[c] += areaNormal;
  }
  offsets->SetValue(toId(nFaces), toId(3 * nFaces));
  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  triangles->SetData(offsets, connectivity);

  auto normals = namedArray<vtkFloatArray>("Normals", nVertices, 3);
  for (std::size_t v = 0; v < nVertices; ++v) {
    const double length = normalSums[v].norm();
    const Eigen::Vector3f n = length > 0.0 ? Eigen::Vector3f((normalSums[v] / length).cast<float>())
                                           : Eigen::Vector3f::UnitY();
    normals->SetTypedTuple(toId(v), n.data());
  }

  auto scalp = namedArray<vtkUnsignedCharArray>("scalp", nFaces);
  scalp->FillValue(0);
  for (const std::int32_t f : scalpFaces) {
    if (f >= 0 && static_cast<std::size_t>(f) < nFaces) scalp->SetValue(f, 1);
  }

  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(floatPoints(mesh.vertices));
  polyData->SetPolys(triangles);
  polyData->GetPointData()->SetNormals(normals);
  polyData->GetCellData()->AddArray(scalp);
  return polyData;
}

vtkSmartPointer<vtkPolyData> toPolyData(const std::vector<Eigen::Vector3d>& polyline) {
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(floatPoints(polyline));
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  if (polyline.size() >= 2) {
    std::vector<vtkIdType> ids(polyline.size());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = toId(i);
    lines->InsertNextCell(toId(ids.size()), ids.data());
  }
  polyData->SetLines(lines);
  return polyData;
}

vtkSmartPointer<vtkImageData> toImageData(const hf::VectorField& field) {
  const auto& grid = field.grid;
  const auto nodes = static_cast<std::size_t>(grid.nodeCount());
  HF_ASSERT(field.vectors.size() == nodes && field.constrained.size() == nodes &&
                field.hops.size() == nodes && field.curve.size() == nodes,
            "field arrays must have one entry per grid node");

  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(grid.dims[0], grid.dims[1], grid.dims[2]);
  image->SetOrigin(grid.origin.x(), grid.origin.y(), grid.origin.z());
  image->SetSpacing(grid.cell, grid.cell, grid.cell);

  // hf::Grid and vtkImageData both store nodes x fastest, so node i is tuple i.
  auto vectors = namedArray<vtkFloatArray>("vectors", nodes, 3);
  auto magnitude = namedArray<vtkFloatArray>("magnitude", nodes);
  auto constrained = namedArray<vtkUnsignedCharArray>("constrained", nodes);
  auto hops = namedArray<vtkIntArray>("hops", nodes);
  auto curve = namedArray<vtkIntArray>("curve", nodes);
  for (std::size_t i = 0; i < nodes; ++i) {
    const Eigen::Vector3f& v = field.vectors[i];
    vectors->SetTypedTuple(toId(i), v.data());
    magnitude->SetValue(toId(i), v.norm());
    constrained->SetValue(toId(i), field.constrained[i]);
    hops->SetValue(toId(i), field.hops[i]);
    curve->SetValue(toId(i), field.curve[i]);
  }
  auto* pointData = image->GetPointData();
  pointData->SetVectors(vectors);
  pointData->AddArray(magnitude);
  pointData->AddArray(constrained);
  pointData->AddArray(hops);
  pointData->AddArray(curve);
  return image;
}

}  // namespace hf::widgets

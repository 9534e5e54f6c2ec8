// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "hf/field/vector_field.h"
#include "hf/geometry/mesh.h"
#include "hf/strands/strand_set.h"

namespace hf::widgets {

// === Core -> VTK adapters
//
// Each adapter makes exactly one copy of the core data (the widgets boundary of STYLE.md §3).
// Points are stored as floats, which is what OpenGL draws; head space is kept (metres, +Y up).

/// \brief Strands as one polyline cell per strand, in strand order.
///
/// Cell arrays: `strand` (int, the strand's index in `strands`, which filters such as
/// vtkTubeFilter copy to every cell they make from it, so a picked cell names its strand),
/// `wisp` (int), `master` (unsigned char, 1 for masters) and `stop` (unsigned char, the
/// `StopReason` code). Point array: `s` (float), the parameter k / (n - 1) of node k along its
/// strand, 0 at the root.
/// \param strands the strands; points in head space, metres.
/// \returns a new polydata with `strands.pointCount()` points and `strands.strandCount()` lines.
/// \complexity O(points).
vtkSmartPointer<vtkPolyData> toPolyData(const hf::StrandSet& strands);

/// \brief A triangle mesh with smooth point normals and a per-face scalp flag.
///
/// Cell array `scalp` (unsigned char): 1 for the faces listed in `scalpFaces`, 0 otherwise.
/// Point normals (`Normals`, active) are the area-weighted mean of the adjacent face normals.
/// \param mesh the mesh in head space, metres.
/// \param scalpFaces mesh face ids to flag as scalp; ids outside the mesh are ignored.
/// \complexity O(vertices + faces).
vtkSmartPointer<vtkPolyData> toPolyData(const hf::TriangleMesh& mesh,
                                        const std::vector<std::int32_t>& scalpFaces = {});

/// \brief One polyline through `polyline`'s points, in order; empty polydata when it has fewer
/// than two points (the points are still stored).
/// \param polyline points in head space, metres.
vtkSmartPointer<vtkPolyData> toPolyData(const std::vector<Eigen::Vector3d>& polyline);

/// \brief The field grid as image data: same dims, origin and spacing, x fastest as in
/// `hf::Grid`.
///
/// Point arrays: `vectors` (3 floats, the active vectors), `magnitude` (float), `constrained`
/// (unsigned char), `hops` (int) and `curve` (int), as documented on `hf::VectorField`.
/// \pre every per-node array of `field` has `field.grid.nodeCount()` entries.
/// \complexity O(nodes).
vtkSmartPointer<vtkImageData> toImageData(const hf::VectorField& field);

}  // namespace hf::widgets

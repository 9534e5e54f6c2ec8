// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <vector>

#include "hf/field/vector_field.h"

class vtkRenderer;

namespace hf::widgets {

// === Angles between two fields

/// \brief Marks a node where two fields cannot be compared (unreached or blocked in either, or
/// a zero vector).
inline constexpr float kNoAngle = -1.0f;

/// \brief The angle between `a` and `b` at every node, in degrees in [0, 180], computed as
/// atan2(|a × b|, a · b) (exactly 0 where the vectors are equal); `kNoAngle` where either field
/// did not reach the node or either vector is zero.
/// \pre `a` and `b` are on the same grid (equal dims).
std::vector<float> fieldAngles(const VectorField& a, const VectorField& b);

// === Angle map layer

/// \brief The angle between two fields on one axis-aligned node plane, drawn as a square per
/// node coloured by degrees (0° pale, 30° orange, 90° red, 180° dark purple), with its colour
/// bar on the left. Nodes without an angle are not drawn. Starts hidden, at axis 0, fraction
/// 0.5 (the same plane rule as `FieldLayers::setSlice`).
///
/// Owns its VTK objects; GUI thread only.
class AngleMapLayer {
 public:
  AngleMapLayer();
  ~AngleMapLayer();
  AngleMapLayer(const AngleMapLayer&) = delete;
  AngleMapLayer& operator=(const AngleMapLayer&) = delete;

  /// \brief Adds the map and its colour bar to `renderer` (moved there when attached before).
  /// \pre `renderer` is not null and outlives this object or the next `attach`.
  void attach(vtkRenderer* renderer);
  /// \brief Also draws the map faintly in `overlay` (HairScene::overlayRenderer, drawn after the
  /// hair), so the slice shows through the hair around it, as the curves do.
  /// \pre `overlay` is not null and outlives this object or the next `attachOverlay`.
  void attachOverlay(vtkRenderer* overlay);
  /// \brief Whether the see-through copy is in an overlay and shown.
  bool seenThroughHair() const noexcept;
  /// \brief Compares `a` (the document's field) with `b` (the other method's); null empties.
  /// \pre both, when given, have equal grid dims.
  void setFields(std::shared_ptr<const VectorField> a, std::shared_ptr<const VectorField> b);
  /// \brief The plane: `axis` 0, 1, 2 and `fraction` in [0, 1] (clamped) across the grid.
  void setSlice(int axis, double fraction);
  /// \brief The node plane shown along the axis: round(fraction * (dims[axis] - 1)).
  int sliceIndex() const;
  void setVisible(bool visible);
  bool visible() const noexcept;

  /// \brief Per node of the whole grid (see `fieldAngles`); empty without fields.
  const std::vector<float>& angles() const noexcept;
  /// \brief The angles of the squares drawn on the plane, in grid order.
  std::vector<float> sliceAngles() const;
  /// \brief Mean and largest angle over every comparable node (0 without any).
  double meanAngle() const;
  double maxAngle() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hf::widgets

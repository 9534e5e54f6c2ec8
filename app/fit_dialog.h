// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDialog>
#include <cstddef>

#include "hf/fit/hairstyle_fit.h"

class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace hf::app {

// === Fit Hairstyle to Reference… (issue 11 §4)

/// \brief The small dialog of Fit Hairstyle to Reference: the guide count K (one curve and one
/// wisp each) and the scale that turns the file's units into metres, with a line saying how
/// large the reference is at that scale (a head is about 20 cm across).
///
/// Controls are named `fit.guides` and `fit.scale`; the hint label `fit.extent`.
class FitDialog : public QDialog {
  Q_OBJECT

 public:
  /// \brief For a reference of `strands` strands whose bounding box is `extent` file units
  /// across at its largest; starts at K = min(100, strands) and `scale`.
  FitDialog(std::size_t strands, double extent, double scale, QWidget* parent = nullptr);

  /// \brief The options chosen: `guides` and `scale`, the rest at their defaults.
  FitOptions options() const;
  /// \brief Sets the fields (for tests and scripted use).
  void setOptions(int guides, double scale);

 private:
  void updateExtent();

  double extent_ = 0.0;
  QSpinBox* guides_ = nullptr;
  QDoubleSpinBox* scale_ = nullptr;
  QLabel* extentLabel_ = nullptr;
};

}  // namespace hf::app

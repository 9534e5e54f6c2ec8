// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>
#include <vector>

#include "hf/constraints/curve_geometry.h"
#include "hf/document/hairstyle_document.h"
#include "hf/strands/curve_fidelity.h"

class QPushButton;
class QTreeWidget;

namespace hf::widgets {

// === Curves panel

/// \brief Lists the document's hairstyle curves (§2.1): a visibility box, the index, the type and
/// what was fitted to it (a straight curve's length, a ponytail's tie point O, a curl curve's
/// A and P of equation (4); every digit in the tooltip) and how well the hair reproduced it (the
/// master's mean distance and the share of the curve followed, or the share of masters through a
/// ponytail's tie), with a Delete button.
///
/// It owns no document: selecting, hiding and deleting only emit intent signals.
class CurvesPanel : public QWidget {
  Q_OBJECT

 public:
  /// \brief An empty list.
  explicit CurvesPanel(QWidget* parent = nullptr);
  ~CurvesPanel() override;

  /// \brief Lists `curves`; `fitted[i]` is curve i's geometry from the last run, or null when it
  /// has not been generated yet. The visibility boxes are kept when the count is unchanged and
  /// reset to visible otherwise. Emits nothing.
  /// `fidelity[i]` is curve i's reproduction figures, shown only where `fitted[i]` is set.
  void setCurves(const std::vector<HairCurve>& curves,
                 const std::vector<const CurveGeometry*>& fitted,
                 const std::vector<CurveFidelity>& fidelity = {});

  /// \brief Number of listed curves.
  int curveCount() const;
  /// \brief The selected curve, or -1.
  int currentCurve() const;
  /// \brief Selects curve `index` (-1: none) and emits `currentCurveChanged`.
  void selectCurve(int index);
  /// \brief Whether curve `index`'s visibility box is unchecked.
  bool curveHidden(int index) const;
  /// \brief The fitted-parameter text shown for curve `index` (empty when out of range).
  QString fitText(int index) const;
  /// \brief The reproduction text shown for curve `index` (empty when out of range).
  QString reproducedText(int index) const;

 signals:
  /// \brief The selection changed to `index` (-1: none).
  void currentCurveChanged(int index);
  /// \brief The user checked or unchecked curve `index`'s visibility box.
  void curveHiddenChanged(int index, bool hidden);
  /// \brief The user asked to delete curve `index` (Delete button or key).
  void deleteRequested(int index);

 protected:
  /// \brief Delete or Backspace asks to delete the selected curve.
  void keyPressEvent(QKeyEvent* event) override;

 private:
  QTreeWidget* tree_ = nullptr;
  QPushButton* delete_ = nullptr;
  bool filling_ = false;
};

}  // namespace hf::widgets

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QWidget>
#include <cstddef>
#include <cstdint>

#include "hf/geometry/grid.h"
#include "hf/strands/growth_trace.h"

class QLabel;
class QGroupBox;
class QPushButton;
class QTableWidget;

namespace hf::widgets {

// === Growth trace inspector (issue 11 §2)

/// \brief The numbers of one step of a master's growth trace: step i/n, the node p, v(p) by
/// equation (2), |v(p)| against s, the surrounding grid nodes with their weights and vectors
/// (a table, with the weights' sum), whether the collision rule projected the direction (with
/// the scalp normal and the directions before and after), and at the last step why growth
/// stopped. First, previous, next and last buttons ask for other steps.
///
/// Read-only: the application owns the trace and the step. Value labels are named
/// `trace.<what>` (`trace.step`, `trace.p`, `trace.v`, `trace.magnitude`, `trace.projected`,
/// `trace.normal`, `trace.before`, `trace.after`, `trace.stop`, `trace.wisp`, `trace.sum`); the
/// table is `trace.weights`, the buttons `trace.first`, `trace.previous`, `trace.next`,
/// `trace.last`.
class TraceInspector : public QWidget {
  Q_OBJECT

 public:
  /// \brief Empty: "Pick a master…" and every value "–".
  explicit TraceInspector(QWidget* parent = nullptr);
  ~TraceInspector() override;

  /// \brief Shows step `step` of `trace`, the master of wisp `wisp` on grid `grid` (for node
  /// coordinates i, j, k).
  /// \pre `step < trace.steps.size()`.
  void showStep(const GrowthTrace& trace, std::size_t step, std::int32_t wisp, const Grid& grid);
  /// \brief Empties every value.
  void clear();
  /// \brief The text shown for `key` ("step", "p", "v", "magnitude", "projected", "stop", ...),
  /// or an empty string for an unknown key.
  QString valueText(const QString& key) const;
  /// \brief The weights in the table, summed (0 when it is empty).
  double tableWeightSum() const;
  /// \brief Rows of the weights table.
  int tableRows() const;

 signals:
  void firstRequested();
  void previousRequested();
  void nextRequested();
  void lastRequested();

 private:
  QLabel* value(const QString& key) const;

  QLabel* hint_ = nullptr;
  QGroupBox* stepBox_ = nullptr;
  QGroupBox* projectionBox_ = nullptr;
  QTableWidget* table_ = nullptr;
};

}  // namespace hf::widgets

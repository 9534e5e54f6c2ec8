// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>
#include <cstdint>
#include <vector>

#include "hf/document/hairstyle_document.h"
#include "hf/strands/edits.h"

class QLabel;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace hf::widgets {

// === Edits panel

/// \brief The wisp selection and the document's list of wisp edits (§2.2): one row per edit
/// with its index, type, wisps (abbreviated), an enabled box, and the last run's report
/// ("applied", "applied: " and a curl's figures, or why it was skipped, in red); Remove, Up and
/// Down buttons act on the current row.
///
/// It owns no document and no selection: every change only emits an intent signal.
class EditsPanel : public QWidget {
  Q_OBJECT

 public:
  /// \brief No selection and no edits.
  explicit EditsPanel(QWidget* parent = nullptr);
  ~EditsPanel() override;

  /// \brief Shows the selected wisps: their count and ids (abbreviated past a dozen). Emits
  /// nothing.
  void setSelection(const std::vector<std::int32_t>& wisps);
  /// \brief The selection text shown ("3 wisps: 4, 7, 9" or "No wisps selected").
  QString selectionText() const;

  /// \brief Lists `edits`; `reports[i]` is edit i's outcome in the last run (missing reports
  /// show "not run yet"). Keeps the current row when it still exists. Emits nothing.
  void setEdits(const std::vector<WispEdit>& edits, const std::vector<EditReport>& reports);
  /// \brief Number of listed edits.
  int editCount() const;
  /// \brief The current edit row, or -1.
  int currentEdit() const;
  /// \brief Makes `index` the current row (-1: none) and emits `editSelected` for a row.
  void selectEdit(int index);
  /// \brief Whether edit `index`'s enabled box is checked.
  bool editEnabled(int index) const;
  /// \brief The text of column `column` (0 index, 1 type, 2 wisps, 3 enabled, 4 report) of
  /// edit `index`; empty when out of range.
  QString editText(int index, int column) const;

  /// \brief Abbreviates `wisps` for display: "4, 7, 9", or the first ones then "… (+N)".
  static QString wispList(const std::vector<std::int32_t>& wisps, int shown = 12);

 signals:
  /// \brief The Clear button was pressed.
  void selectionClearRequested();
  /// \brief The user checked or unchecked edit `index`'s enabled box. Queued (emitted from the
  /// event loop), so a receiver may refill the panel.
  void editEnabledToggled(int index, bool enabled);
  /// \brief The user asked to remove edit `index` (Remove button, Delete key).
  void editRemoveRequested(int index);
  /// \brief The user asked to move edit `index` to `newIndex` (Up or Down).
  void editMoveRequested(int index, int newIndex);
  /// \brief The user made edit `index` current (so the app can select its wisps).
  void editSelected(int index);

 protected:
  /// \brief Delete or Backspace asks to remove the current edit.
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void onItemChanged(QTreeWidgetItem* item, int column);
  void onCurrentChanged();
  void updateButtons();

  QLabel* selection_ = nullptr;
  QPushButton* clear_ = nullptr;
  QTreeWidget* tree_ = nullptr;
  QPushButton* remove_ = nullptr;
  QPushButton* up_ = nullptr;
  QPushButton* down_ = nullptr;
  bool filling_ = false;
};

}  // namespace hf::widgets

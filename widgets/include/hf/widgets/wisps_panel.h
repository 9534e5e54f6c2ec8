// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>
#include <QWidget>
#include <cstdint>
#include <vector>

#include "hf/pipeline.h"

class QLineEdit;
class QTreeWidget;
class QTreeWidgetItem;

namespace hf::widgets {

// === Wisps panel

/// \brief The wisps of the last result as a sortable list, to pick wisps from (§2.2: edits act
/// on selected wisps): one row per wisp with its id, member count, master node count, master
/// length (cm), master stop reason, governing curl curve and whether an edit changed it.
///
/// Click selects one wisp, Ctrl+click toggles one and Shift+click extends from the last
/// clicked row (Qt's extended selection, close to the viewport's Shift adds, Ctrl toggles).
/// Headers sort numerically. A filter line shows only the wisps whose id is listed ("3, 7-12")
/// or whose row contains the text ("cut"); hidden rows keep their selection.
///
/// It owns no document and no selection: a change by the user only emits
/// `selectionRequested`, and the application answers with `setSelection`.
/// \see Wang 2009, Sketch-based method for interactive hairstyling, §2.2
class WispsPanel : public QWidget {
  Q_OBJECT

 public:
  /// \brief The columns, in order.
  enum class Column { Wisp = 0, Members, Nodes, Length, Stop, Curl, Edited };
  static constexpr int kColumnCount = 7;  ///< number of columns

  /// \brief An empty list.
  explicit WispsPanel(QWidget* parent = nullptr);
  ~WispsPanel() override;

  /// \brief Lists the wisps of `result`: one row per master of `result.masters` (none when it
  /// is null); members are counted from `result.members`, the curl and edited columns come
  /// from `result.curlOwner` and `result.edited` (blank when null). Keeps the selected wisps
  /// that still exist (the first scrolled into view), the sort column and the filter. Emits
  /// nothing.
  /// \complexity O(masters' nodes + members), with one item per wisp; 1000 wisps fill in a few
  ///   milliseconds.
  void setWisps(const PipelineResult& result);
  /// \brief Selects the rows of `wisps` (any order; ids without a row are ignored), deselects
  /// the others and scrolls the first selected row into view. Emits nothing.
  void setSelection(const std::vector<std::int32_t>& wisps);
  /// \brief The selected wisps, sorted ascending, hidden rows included.
  std::vector<std::int32_t> selectedWisps() const;

  /// \brief Puts `filter` in the filter line, which then shows only the rows it matches (see
  /// `matchesFilter`); empty shows every row. Keeps the selection and emits nothing.
  void setFilter(const QString& filter);
  /// \brief The filter line's text.
  QString filter() const;
  /// \brief Whether a row matches `filter`: when every comma- or space-separated term is an id
  /// ("7") or an id range ("7-12"), whether `wisp` is one of them; otherwise whether one of the
  /// row's `texts` contains `filter` (ignoring case). An empty filter matches every row.
  static bool matchesFilter(const QString& filter, std::int32_t wisp, const QStringList& texts);

  /// \brief Number of listed wisps (rows), hidden ones included.
  int wispCount() const;
  /// \brief Number of rows the filter shows.
  int visibleWispCount() const;
  /// \brief The text of `column` in the row of `wisp` ("–" for no curl curve, "yes" or empty
  /// for edited); empty when there is no such row.
  QString wispText(std::int32_t wisp, Column column) const;
  /// \brief The wisp of the row shown at position `row` (in the current sort order), or -1.
  std::int32_t wispAt(int row) const;

 signals:
  /// \brief The user changed the list's selection; `wisps` is the new one, sorted and unique.
  void selectionRequested(const std::vector<std::int32_t>& wisps);
  /// \brief The user double-clicked the row of `wisp` (to frame the view on it).
  void wispActivated(std::int32_t wisp);

 private:
  void applyFilter();
  void onSelectionChanged();
  QTreeWidgetItem* itemOf(std::int32_t wisp) const;

  QLineEdit* filter_ = nullptr;
  QTreeWidget* tree_ = nullptr;
  bool filling_ = false;
};

}  // namespace hf::widgets

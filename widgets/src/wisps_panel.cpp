// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/wisps_panel.h"

#include <QHeaderView>
#include <QItemSelection>
#include <QLineEdit>
#include <QRegularExpression>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <array>
#include <utility>

namespace hf::widgets {
namespace {

using Column = WispsPanel::Column;

constexpr int columnIndex(Column column) { return static_cast<int>(column); }

static_assert(columnIndex(Column::Edited) + 1 == WispsPanel::kColumnCount);

constexpr int kWispColumn = columnIndex(Column::Wisp);
/// Right-aligned, and sorted by the number in Qt::UserRole.
constexpr std::array kNumericColumns{columnIndex(Column::Wisp), columnIndex(Column::Members),
                                     columnIndex(Column::Nodes), columnIndex(Column::Length),
                                     columnIndex(Column::Curl)};
const QString kNoCurl = QStringLiteral("–");

/// A wisp's row: columns holding a number in Qt::UserRole sort by it, the others by text; ties
/// go by wisp id, so every order is total and stable across refills.
class WispItem : public QTreeWidgetItem {
 public:
  WispItem() : QTreeWidgetItem(UserType) {}

  std::int32_t wisp() const { return data(kWispColumn, Qt::UserRole).value<std::int32_t>(); }

  bool operator<(const QTreeWidgetItem& other) const override {
    const auto& that = static_cast<const WispItem&>(other);
    const int column = treeWidget() ? treeWidget()->sortColumn() : kWispColumn;
    const QVariant a = data(column, Qt::UserRole), b = that.data(column, Qt::UserRole);
    if (a.isValid() && b.isValid()) {
      const double x = a.toDouble(), y = b.toDouble();
      if (x < y || y < x) return x < y;
    } else if (const int order = text(column).compare(that.text(column)); order != 0) {
      return order < 0;
    }
    return wisp() < that.wisp();
  }
};

std::int32_t wispOf(const QTreeWidgetItem* item) {
  return static_cast<const WispItem*>(item)->wisp();
}

/// Polyline length of strand `s`, metres.
double strandLength(const StrandSet& set, std::size_t s) {
  double length = 0.0;
  const Eigen::Vector3d* p = set.begin(s);
  for (std::size_t k = 1; k < set.size(s); ++k) length += (p[k] - p[k - 1]).norm();
  return length;
}

/// Member strands per wisp id, for ids 0 .. `wispCount` - 1.
std::vector<int> memberCounts(const StrandSet* members, std::size_t wispCount) {
  std::vector<int> counts(wispCount, 0);
  if (!members) return counts;
  for (const std::int32_t w : members->wisp) {
    if (w >= 0 && static_cast<std::size_t>(w) < wispCount) ++counts[static_cast<std::size_t>(w)];
  }
  return counts;
}

/// A parsed filter: id ranges when every term is an id or a range, else a text to look for.
struct WispFilter {
  std::vector<std::pair<std::int32_t, std::int32_t>> ranges;  ///< inclusive
  QString text;                                               ///< empty: ranges (or none)
};

WispFilter parseFilter(const QString& filter) {
  static const QRegularExpression kDash(QStringLiteral("\\s*-\\s*"));
  static const QRegularExpression kSeparators(QStringLiteral("[,\\s]+"));
  static const QRegularExpression kTerm(QStringLiteral("^(\\d+)(?:-(\\d+))?$"));
  WispFilter parsed;
  const QString trimmed = filter.trimmed();
  QString normalised = trimmed;
  normalised.replace(kDash, QStringLiteral("-"));
  for (const QString& term : normalised.split(kSeparators, Qt::SkipEmptyParts)) {
    const QRegularExpressionMatch match = kTerm.match(term);
    if (!match.hasMatch()) return {{}, trimmed};
    const std::int32_t first = match.captured(1).toInt();
    const std::int32_t last = match.captured(2).isEmpty() ? first : match.captured(2).toInt();
    parsed.ranges.emplace_back(std::min(first, last), std::max(first, last));
  }
  return parsed;
}

bool matches(const WispFilter& filter, std::int32_t wisp, const QStringList& texts) {
  if (!filter.text.isEmpty()) {
    return std::any_of(texts.begin(), texts.end(), [&](const QString& text) {
      return text.contains(filter.text, Qt::CaseInsensitive);
    });
  }
  if (filter.ranges.empty()) return true;
  return std::any_of(filter.ranges.begin(), filter.ranges.end(), [&](const auto& range) {
    return range.first <= wisp && wisp <= range.second;
  });
}

QStringList rowTexts(const QTreeWidgetItem* item) {
  QStringList texts;
  for (int c = 0; c < WispsPanel::kColumnCount; ++c) texts << item->text(c);
  return texts;
}

}  // namespace

WispsPanel::WispsPanel(QWidget* parent) : QWidget(parent) {
  filter_ = new QLineEdit;
  filter_->setObjectName("wisps.filter");
  filter_->setPlaceholderText(tr("Filter: ids like 3, 7-12, or text"));
  filter_->setClearButtonEnabled(true);

  tree_ = new QTreeWidget;
  tree_->setObjectName("wisps.list");
  tree_->setColumnCount(kColumnCount);
  tree_->setHeaderLabels({tr("Wisp"), tr("Members"), tr("Nodes"), tr("Length (cm)"), tr("Stop"),
                          tr("Curl"), tr("Edited")});
  QTreeWidgetItem* header = tree_->headerItem();
  header->setToolTip(columnIndex(Column::Members), tr("Member strands of the wisp"));
  header->setToolTip(columnIndex(Column::Nodes), tr("Nodes of the wisp's master strand"));
  header->setToolTip(columnIndex(Column::Length), tr("Length of the master strand, cm"));
  header->setToolTip(columnIndex(Column::Stop), tr("Why the master strand stopped growing"));
  header->setToolTip(columnIndex(Column::Curl), tr("The curl curve that curls the wisp"));
  header->setToolTip(columnIndex(Column::Edited), tr("Whether an edit changed the master"));
  tree_->setRootIsDecorated(false);
  tree_->setUniformRowHeights(true);
  tree_->setAlternatingRowColors(true);
  tree_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  tree_->setSelectionBehavior(QAbstractItemView::SelectRows);
  tree_->header()->setStretchLastSection(true);
  tree_->setSortingEnabled(true);
  tree_->sortByColumn(kWispColumn, Qt::AscendingOrder);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(filter_);
  layout->addWidget(tree_, 1);

  connect(filter_, &QLineEdit::textChanged, this, &WispsPanel::applyFilter);
  connect(tree_, &QTreeWidget::itemSelectionChanged, this, &WispsPanel::onSelectionChanged);
  connect(tree_, &QTreeWidget::itemDoubleClicked, this,
          [this](QTreeWidgetItem* item) { emit wispActivated(wispOf(item)); });
}

WispsPanel::~WispsPanel() = default;

void WispsPanel::setWisps(const PipelineResult& result) {
  const std::vector<std::int32_t> kept = selectedWisps();
  filling_ = true;
  tree_->setUpdatesEnabled(false);
  tree_->setSortingEnabled(false);  // keeps the sort indicator; sorting again once, below
  tree_->clear();

  QList<QTreeWidgetItem*> items;
  if (result.masters) {
    const StrandSet& masters = *result.masters;
    const std::size_t count = masters.strandCount();
    const std::vector<int> members = memberCounts(result.members.get(), count);
    items.reserve(static_cast<int>(count));
    for (std::size_t i = 0; i < count; ++i) {
      const std::int32_t wisp = masters.wisp[i];
      const auto wispIndex = static_cast<std::size_t>(wisp);
      const int memberCount = wisp >= 0 && wispIndex < count ? members[wispIndex] : 0;
      const double length = strandLength(masters, i);
      const std::int32_t curl =
          result.curlOwner && i < result.curlOwner->size() ? (*result.curlOwner)[i] : -1;
      const bool edited = result.edited && i < result.edited->size() && (*result.edited)[i];

      auto* item = new WispItem;
      item->setText(kWispColumn, QString::number(wisp));
      item->setData(kWispColumn, Qt::UserRole, wisp);
      item->setText(columnIndex(Column::Members), QString::number(memberCount));
      item->setData(columnIndex(Column::Members), Qt::UserRole, memberCount);
      item->setText(columnIndex(Column::Nodes), QString::number(masters.size(i)));
      item->setData(columnIndex(Column::Nodes), Qt::UserRole,
                    static_cast<qulonglong>(masters.size(i)));
      item->setText(columnIndex(Column::Length), QString::number(100.0 * length, 'f', 1));
      item->setData(columnIndex(Column::Length), Qt::UserRole, length);
      item->setText(columnIndex(Column::Stop),
                    QString::fromLatin1(stopReasonName(masters.stop[i])));
      item->setText(columnIndex(Column::Curl), curl >= 0 ? QString::number(curl) : kNoCurl);
      item->setData(columnIndex(Column::Curl), Qt::UserRole, curl);
      item->setText(columnIndex(Column::Edited), edited ? tr("yes") : QString());
      for (const int c : kNumericColumns) {
        item->setTextAlignment(c, Qt::AlignRight | Qt::AlignVCenter);
      }
      items.append(item);
    }
  }
  tree_->addTopLevelItems(items);
  tree_->setSortingEnabled(true);
  applyFilter();  // items can be hidden only once they are in the tree
  filling_ = false;
  setSelection(kept);
  tree_->setUpdatesEnabled(true);
}

void WispsPanel::setSelection(const std::vector<std::int32_t>& wisps) {
  std::vector<std::int32_t> wanted = wisps;
  std::sort(wanted.begin(), wanted.end());
  auto isWanted = [&](int row) {
    return std::binary_search(wanted.begin(), wanted.end(), wispOf(tree_->topLevelItem(row)));
  };
  // Contiguous runs of rows make one range each, so selecting many wisps stays linear.
  QItemSelection selection;
  QAbstractItemModel* model = tree_->model();
  const int rows = tree_->topLevelItemCount();
  int firstRow = -1;
  int row = 0;
  while (row < rows) {
    if (!isWanted(row)) {
      ++row;
      continue;
    }
    if (firstRow < 0) firstRow = row;
    int last = row;
    while (last + 1 < rows && isWanted(last + 1)) ++last;
    selection.select(model->index(row, 0), model->index(last, kColumnCount - 1));
    row = last + 1;
  }
  const bool wasFilling = std::exchange(filling_, true);
  tree_->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect);
  if (firstRow >= 0) {
    tree_->selectionModel()->setCurrentIndex(model->index(firstRow, 0),
                                             QItemSelectionModel::NoUpdate);
    tree_->scrollToItem(tree_->topLevelItem(firstRow));
  }
  filling_ = wasFilling;
}

std::vector<std::int32_t> WispsPanel::selectedWisps() const {
  // The selection model, not QTreeWidget::selectedItems, which leaves out hidden rows.
  std::vector<std::int32_t> wisps;
  for (const QModelIndex& index : tree_->selectionModel()->selectedRows(kWispColumn)) {
    wisps.push_back(wispOf(tree_->topLevelItem(index.row())));
  }
  std::sort(wisps.begin(), wisps.end());
  wisps.erase(std::unique(wisps.begin(), wisps.end()), wisps.end());
  return wisps;
}

void WispsPanel::setFilter(const QString& filter) {
  filter_->setText(filter);  // textChanged applies it
}

QString WispsPanel::filter() const { return filter_->text(); }

bool WispsPanel::matchesFilter(const QString& filter, std::int32_t wisp, const QStringList& texts) {
  return matches(parseFilter(filter), wisp, texts);
}

int WispsPanel::wispCount() const { return tree_->topLevelItemCount(); }

int WispsPanel::visibleWispCount() const {
  int visible = 0;
  for (int row = 0; row < tree_->topLevelItemCount(); ++row) {
    visible += tree_->topLevelItem(row)->isHidden() ? 0 : 1;
  }
  return visible;
}

QString WispsPanel::wispText(std::int32_t wisp, Column column) const {
  const QTreeWidgetItem* item = itemOf(wisp);
  return item ? item->text(static_cast<int>(column)) : QString();
}

std::int32_t WispsPanel::wispAt(int row) const {
  if (row < 0 || row >= tree_->topLevelItemCount()) return -1;
  return wispOf(tree_->topLevelItem(row));
}

void WispsPanel::applyFilter() {
  const WispFilter parsed = parseFilter(filter_->text());
  const bool updates = tree_->updatesEnabled();
  tree_->setUpdatesEnabled(false);
  for (int row = 0; row < tree_->topLevelItemCount(); ++row) {
    QTreeWidgetItem* item = tree_->topLevelItem(row);
    item->setHidden(!matches(parsed, wispOf(item), rowTexts(item)));
  }
  tree_->setUpdatesEnabled(updates);
}

void WispsPanel::onSelectionChanged() {
  if (!filling_) emit selectionRequested(selectedWisps());
}

QTreeWidgetItem* WispsPanel::itemOf(std::int32_t wisp) const {
  for (int row = 0; row < tree_->topLevelItemCount(); ++row) {
    if (wispOf(tree_->topLevelItem(row)) == wisp) return tree_->topLevelItem(row);
  }
  return nullptr;
}

}  // namespace hf::widgets

// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/widgets/parameters_panel.h"

#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QRandomGenerator>
#include <QRegularExpressionValidator>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "hf/assert.h"

namespace hf::widgets {
namespace {

/// d(s) of the knots as the document defines it: linear between knots, constant outside.
double deviationAt(const std::vector<Eigen::Vector2d>& knots, double s) {
  if (knots.empty()) return 0.0;
  if (s <= knots.front().x()) return knots.front().y();
  for (std::size_t i = 1; i < knots.size(); ++i) {
    if (s <= knots[i].x()) {
      const double span = knots[i].x() - knots[i - 1].x();
      const double t = span > 0.0 ? (s - knots[i - 1].x()) / span : 1.0;
      return knots[i - 1].y() + t * (knots[i].y() - knots[i - 1].y());
    }
  }
  return knots.back().y();
}

/// A small plot of d(s) over s in [0, 1] with its knots.
class DeviationPlot : public QWidget {
 public:
  DeviationPlot() {
    setMinimumHeight(70);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setToolTip(ParametersPanel::tr(
        "d(s): member deviation from the master along the strand (equation 3)"));
  }
  void setKnots(std::vector<Eigen::Vector2d> knots) {
    knots_ = std::move(knots);
    update();
  }
  QSize sizeHint() const override { return {200, 76}; }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF frame = QRectF(rect()).adjusted(28.5, 6.5, -8.5, -16.5);
    p.fillRect(frame, palette().base());
    p.setPen(QPen(palette().mid().color(), 1.0));
    p.drawRect(frame);
    double top = 0.0;
    for (const auto& k : knots_) top = std::max(top, k.y());
    top = top > 0.0 ? top * 1.15 : 1.0;
    auto map = [&](double s, double d) {
      return QPointF(frame.left() + s * frame.width(), frame.bottom() - d / top * frame.height());
    };
    p.setPen(palette().text().color());
    QFont small = font();
    small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
    p.setFont(small);
    p.drawText(QRectF(0, frame.top() - 6, 25, 14), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(top, 'g', 2));
    p.drawText(QRectF(0, frame.bottom() - 8, 25, 14), Qt::AlignRight | Qt::AlignVCenter, "0");
    p.drawText(QRectF(frame.left() - 10, frame.bottom() + 2, 20, 12), Qt::AlignCenter, "0");
    p.drawText(QRectF(frame.right() - 10, frame.bottom() + 2, 20, 12), Qt::AlignCenter, "1");
    p.drawText(QRectF(frame.left(), frame.bottom() + 2, frame.width(), 12), Qt::AlignCenter, "s");
    QPainterPath curve;
    constexpr int kSamples = 64;
    for (int i = 0; i <= kSamples; ++i) {
      const double s = static_cast<double>(i) / kSamples;
      const QPointF q = map(s, deviationAt(knots_, s));
      if (i == 0) {
        curve.moveTo(q);
      } else {
        curve.lineTo(q);
      }
    }
    p.setPen(QPen(palette().highlight().color(), 1.8));
    p.drawPath(curve);
    p.setBrush(palette().highlight());
    p.setPen(QPen(palette().base().color(), 1.0));
    for (const auto& k : knots_) p.drawEllipse(map(k.x(), k.y()), 3.5, 3.5);
  }

 private:
  std::vector<Eigen::Vector2d> knots_;
};

QGroupBox* group(const QString& title, QFormLayout** form) {
  auto* box = new QGroupBox(title);
  *form = new QFormLayout(box);
  (*form)->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  (*form)->setLabelAlignment(Qt::AlignLeft | Qt::AlignVCenter);
  return box;
}

QString formatKnot(double value) { return QString::number(value, 'g', 6); }

// === How each parameter of the table (hf/document/parameters.h) is shown

/// The form's presentation of one number or integer parameter; its range, unit and meaning come
/// from the table.
struct Row {
  const Parameter* parameter;
  const char* label;
  int decimals = 0;   ///< shown decimals (numbers)
  double step = 1.0;  ///< arrow step, in shown units
};

const std::array<Row, 4> kHeadRows{{
    {&params::kHeadScale, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Scale"), 4, 0.001},
    {&params::kCrownDepth, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Crown depth"), 1, 1.0},
    {&params::kForeheadDepth, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Forehead depth"), 1, 1.0},
    {&params::kFaceNormalZ, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Face normal z"), 3, 0.05},
}};
const std::array<Row, 2> kGridRows{{
    {&params::kGridCell, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Cell size"), 2, 0.5},
    {&params::kGridPadding, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Padding"), 1, 5.0},
}};
const std::array<Row, 1> kSigmaRows{{
    {&params::kFieldSigma, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Decrease σ"), 4, 0.001},
}};
const std::array<Row, 1> kTieRows{{
    {&params::kTieOffset, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Tie offset"), 1, 1.0},
}};
const std::array<Row, 3> kGrowthRows{{
    {&params::kGrowthStep, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Segment l"), 2, 0.5},
    {&params::kGrowthStop, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Stop s"), 3, 0.01},
    {&params::kMaxNodes, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Max nodes")},
}};
const std::array<Row, 5> kWispRows{{
    {&params::kWispCount, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Wisps K")},
    {&params::kWispStrands, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Strands N")},
    {&params::kWispDensity, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Density"), 3, 0.05},
    {&params::kLengthSpread, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Length spread L")},
    {&params::kTwist, QT_TRANSLATE_NOOP("hf::widgets::ParametersPanel", "Twist θ"), 1, 5.0},
}};

/// A spin box that says when it refuses typed text (out of range, not a number) instead of
/// silently restoring its value, and whose size hint ignores a huge (unbounded) range.
template <class Base>
class RangeBox : public Base {
 public:
  std::function<void(const QString&)> refused;

  void fixup(QString& input) const override {
    if (refused) refused(input);
    Base::fixup(input);
  }
  QSize sizeHint() const override { return {96, Base::sizeHint().height()}; }
  QSize minimumSizeHint() const override { return {64, Base::minimumSizeHint().height()}; }
};

double shownScale(const Parameter& parameter) {
  return parameter.unit == Unit::Metres ? 1000.0 : 1.0;
}

QString shownUnit(const Parameter& parameter) {
  switch (parameter.unit) {
    case Unit::Metres: return ParametersPanel::tr("mm");
    case Unit::Degrees: return QStringLiteral("°");
    case Unit::None: break;
  }
  return {};
}

QString shownRange(const Parameter& parameter) {
  if (parameter.type != ParameterType::Number) {
    return QString::fromStdString(rangeText(parameter));
  }
  const QString text = QString::fromStdString(parameter.range.scaled(shownScale(parameter)).text());
  const QString unit = shownUnit(parameter);
  return unit.isEmpty() || text == QStringLiteral("any") ? text : text + QStringLiteral(" ") + unit;
}

QString parameterToolTip(const Parameter& parameter) {
  QString tip = QString::fromUtf8(parameter.meaning.data(), static_cast<int>(parameter.meaning.size()));
  const QString range = shownRange(parameter);
  if (!range.isEmpty()) tip += QStringLiteral("\n") + ParametersPanel::tr("Range: %1").arg(range);
  return tip + QStringLiteral("\n\n") +
         ParametersPanel::tr("Document key: %1")
             .arg(QString::fromUtf8(parameter.key.data(), static_cast<int>(parameter.key.size())));
}

}  // namespace

ParametersPanel::ParametersPanel(QWidget* parent) : QWidget(parent) {
  auto* content = new QWidget;
  auto* column = new QVBoxLayout(content);
  column->setContentsMargins(4, 4, 4, 4);
  QFormLayout* form = nullptr;
  column->addWidget(group(tr("Head"), &form));
  addHeadRows(form);
  column->addWidget(group(tr("Grid (§1.2)"), &form));
  addRows(form, kGridRows);
  column->addWidget(group(tr("Field (equations 1, 2)"), &form));
  addChoice(form, params::kFieldMethod, tr("Method"),
            {tr("Propagation (eq. 1)"), tr("Laplace (harmonic)")});
  addRows(form, kSigmaRows);
  addChoice(form, params::kFieldSampling, tr("Sampling"), {tr("Inverse distance (eq. 2)"), tr("Trilinear")});
  addRows(form, kTieRows);
  column->addWidget(group(tr("Growth (§1.2)"), &form));
  addRows(form, kGrowthRows);
  column->addWidget(group(tr("Wisps (§1.3)"), &form));
  addRows(form, kWispRows);
  addDeviation(form);
  column->addWidget(group(tr("Randomness"), &form));
  addSeed(form);
  column->addStretch(1);
  alignLabels(content);

  auto* scroll = new QScrollArea;
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  // Above the scrolled form, so the one-line message is seen wherever the form is scrolled to.
  message_ = new QLabel;
  message_->setObjectName("param.message");
  message_->setWordWrap(true);
  message_->setContentsMargins(4, 2, 4, 2);
  message_->setStyleSheet(QStringLiteral("color: #b00020;"));
  message_->hide();
  layout->addWidget(message_);
  layout->addWidget(scroll);

  setDocument(document_);
}

void ParametersPanel::prepare(QWidget* editor, const Parameter& parameter, bool ignoreWheel) {
  editor->setObjectName(QStringLiteral("param.") +
                        QString::fromUtf8(parameter.key.data(), static_cast<int>(parameter.key.size())));
  editor->setToolTip(parameterToolTip(parameter));
  if (!ignoreWheel) return;
  // Editors ignore the wheel unless focused (the panel scrolls).
  editor->setFocusPolicy(Qt::StrongFocus);
  editor->installEventFilter(this);
}

template <class Rows>
void ParametersPanel::addRows(QFormLayout* form, const Rows& rows) {
  for (const Row& row : rows) {
    if (row.parameter->type == ParameterType::Integer) {
      addInteger(form, *row.parameter, tr(row.label));
    } else {
      addNumber(form, *row.parameter, tr(row.label), row.decimals, row.step);
    }
  }
}

void ParametersPanel::refuse(const Parameter& parameter, const QString& input, const QString& kept) {
  QString value = input.trimmed();
  const QString unit = shownUnit(parameter);
  if (!unit.isEmpty() && value.endsWith(unit)) value.chop(unit.size());
  value = value.trimmed();
  const QString key = QString::fromUtf8(parameter.key.data(), static_cast<int>(parameter.key.size()));
  const QString what = value.isEmpty() ? tr("an empty value") : QStringLiteral("%1 %2").arg(value, unit).trimmed();
  showMessage(tr("%1: %2 is out of range (%3); kept %4").arg(key, what, shownRange(parameter), kept));
}

void ParametersPanel::addNumber(QFormLayout* form, const Parameter& parameter, const QString& label,
                                int decimals, double step) {
  auto* box = new RangeBox<QDoubleSpinBox>;
  prepare(box, parameter);
  // Spin boxes report a value only when editing is finished (Enter, focus out) or on an arrow
  // step, never per keystroke.
  box->setKeyboardTracking(false);
  box->setAlignment(Qt::AlignRight);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  // The table's range in shown units: an open end is the nearest shown value inside it.
  const double scale = shownScale(parameter);
  const Bound range = parameter.range.scaled(scale);
  const double tick = std::pow(10.0, -decimals);
  const double huge = std::numeric_limits<double>::max();
  const double lo = std::isinf(range.lo) ? -huge : range.lo + (range.loOpen ? tick : 0.0);
  const double hi = std::isinf(range.hi) ? huge : range.hi - (range.hiOpen ? tick : 0.0);
  box->setRange(lo, hi);
  const QString unit = shownUnit(parameter);
  if (!unit.isEmpty()) box->setSuffix(QStringLiteral(" ") + unit);
  box->refused = [this, box, &parameter](const QString& input) {
    refuse(parameter, input, box->textFromValue(box->value()) + box->suffix());
  };
  form->addRow(label, box);
  fillers_.push_back([this, box, &parameter, scale] { box->setValue(parameterNumber(document_, parameter) * scale); });
  connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, &parameter, scale](double v) {
    edit([&](HairstyleDocument& d) { setParameterNumber(d, parameter, v / scale); });
  });
}

void ParametersPanel::addInteger(QFormLayout* form, const Parameter& parameter, const QString& label) {
  auto* box = new RangeBox<QSpinBox>;
  prepare(box, parameter);
  box->setKeyboardTracking(false);
  box->setAlignment(Qt::AlignRight);
  const Bound& range = parameter.range;
  box->setRange(std::isinf(range.lo) ? std::numeric_limits<int>::min() : static_cast<int>(range.lo),
                std::isinf(range.hi) ? std::numeric_limits<int>::max() : static_cast<int>(range.hi));
  box->refused = [this, box, &parameter](const QString& input) {
    refuse(parameter, input, QString::number(box->value()));
  };
  form->addRow(label, box);
  fillers_.push_back([this, box, &parameter] { box->setValue(static_cast<int>(parameterNumber(document_, parameter))); });
  connect(box, qOverload<int>(&QSpinBox::valueChanged), this, [this, &parameter](int v) {
    edit([&](HairstyleDocument& d) { setParameterNumber(d, parameter, v); });
  });
}

void ParametersPanel::addHeadRows(QFormLayout* form) {
  headMesh_ = new QLabel;
  headMesh_->setObjectName("param.head.mesh");
  headMesh_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  headMesh_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  auto* openHead = new QToolButton;
  openHead->setText(QStringLiteral("…"));
  openHead->setToolTip(tr("Choose a head mesh (OBJ, PLY, OFF, STL)"));
  connect(openHead, &QToolButton::clicked, this, &ParametersPanel::openHeadRequested);
  auto* meshRow = new QHBoxLayout;
  meshRow->addWidget(headMesh_, 1);
  meshRow->addWidget(openHead);
  form->addRow(tr("Mesh"), meshRow);
  fillers_.push_back([this] {
    const QString path = QString::fromStdString(document_.head.mesh);
    headMesh_->setText(path.isEmpty() ? tr("Built-in mannequin") : QFileInfo(path).fileName());
    headMesh_->setToolTip(path.isEmpty() ? tr("The mannequin head generated by HairFlow") : path);
  });
  addRows(form, kHeadRows);
}

void ParametersPanel::addChoice(QFormLayout* form, const Parameter& parameter, const QString& label,
                                const QStringList& items) {
  HF_ASSERT(static_cast<std::size_t>(items.size()) == parameter.choices.size(), "one item per choice");
  auto* box = new QComboBox;
  prepare(box, parameter);
  for (int i = 0; i < items.size(); ++i) box->addItem(items[i], i);  // data: the choice's index
  box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  box->setMinimumContentsLength(8);
  form->addRow(label, box);
  const Parameter* p = &parameter;
  fillers_.push_back([this, box, p] { box->setCurrentIndex(box->findData(static_cast<int>(choiceIndex(document_, *p)))); });
  connect(box, qOverload<int>(&QComboBox::activated), this, [this, box, p](int) {
    edit([&](HairstyleDocument& d) { setChoiceIndex(d, *p, static_cast<std::size_t>(box->currentData().toInt())); });
  });
}

void ParametersPanel::addDeviation(QFormLayout* form) {
  // d(s): knots in a table, a line a·s + b, and a plot.
  plot_ = new DeviationPlot;
  form->addRow(new QLabel(tr("Deviation d(s)")));
  form->addRow(plot_);
  knots_ = new QTableWidget(0, 2);
  prepare(knots_, params::kDeviation, false);
  knots_->setHorizontalHeaderLabels({"s", "d"});
  knots_->verticalHeader()->setVisible(false);
  knots_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  knots_->verticalHeader()->setDefaultSectionSize(knots_->fontMetrics().height() + 6);
  knots_->setMaximumHeight(5 * (knots_->fontMetrics().height() + 6) + 4);
  knots_->setSelectionBehavior(QAbstractItemView::SelectRows);
  form->addRow(knots_);
  connect(knots_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem*) {
    if (!filling_) readDeviationTable();
  });
  form->addRow(deviationButtons());
  fillers_.push_back([this] { fillDeviation(); });
}

QLayout* ParametersPanel::deviationButtons() {
  auto* addKnot = new QToolButton;
  addKnot->setText(QStringLiteral("+"));
  addKnot->setToolTip(tr("Add a knot"));
  auto* removeKnot = new QToolButton;
  removeKnot->setText(QStringLiteral("−"));
  removeKnot->setToolTip(tr("Remove the selected knot"));
  lineA_ = new QDoubleSpinBox;
  lineB_ = new QDoubleSpinBox;
  // d(1) = a + b and d(0) = b lie in the range of d, so a spans its width either way.
  const Bound& dRange = params::kDeviation.range;
  lineA_->setRange(-dRange.hi, dRange.hi);
  lineB_->setRange(dRange.lo, dRange.hi);
  for (auto* box : {lineA_, lineB_}) {
    box->setDecimals(3);
    box->setSingleStep(0.1);
    box->setFocusPolicy(Qt::StrongFocus);
    box->installEventFilter(this);
    box->setMinimumWidth(56);
  }
  lineA_->setObjectName("param.wisps.deviation.a");
  lineB_->setObjectName("param.wisps.deviation.b");
  lineA_->setToolTip(tr("Slope a of d(s) = a·s + b, in [%1, %2]").arg(-dRange.hi).arg(dRange.hi));
  lineB_->setToolTip(tr("Offset b of d(s) = a·s + b, in [%1, %2]").arg(dRange.lo).arg(dRange.hi));
  auto* useLine = new QPushButton(tr("Set"));
  useLine->setObjectName("param.wisps.deviation.line");
  useLine->setToolTip(
      tr("Replace the knots by the line d(s) = a·s + b (the paper uses d(s) = s + 1)"));
  auto* knotRow = new QHBoxLayout;
  knotRow->addWidget(addKnot);
  knotRow->addWidget(removeKnot);
  knotRow->addSpacing(6);
  knotRow->addWidget(new QLabel("a"));
  knotRow->addWidget(lineA_, 1);
  knotRow->addWidget(new QLabel("b"));
  knotRow->addWidget(lineB_, 1);
  knotRow->addWidget(useLine);
  connect(addKnot, &QToolButton::clicked, this, [this] { edit(addKnotTo); });
  connect(removeKnot, &QToolButton::clicked, this, [this] {
    const int row = knots_->currentRow();
    if (row < 0 || document_.wisps.deviation.size() <= 1) return;
    edit([row](HairstyleDocument& d) { d.wisps.deviation.erase(d.wisps.deviation.begin() + row); });
  });
  connect(useLine, &QPushButton::clicked, this, [this] {
    const double a = lineA_->value();
    const double b = lineB_->value();
    edit([a, b](HairstyleDocument& doc) { doc.wisps.deviation = {{0.0, b}, {1.0, a + b}}; });
  });
  return knotRow;
}

void ParametersPanel::addKnotTo(HairstyleDocument& d) {
  auto& k = d.wisps.deviation;
  if (k.empty()) {
    k.emplace_back(0.0, 1.0);
  } else if (k.back().x() < 1.0) {
    k.emplace_back(1.0, k.back().y());
  } else if (k.size() >= 2) {
    const Eigen::Vector2d mid = 0.5 * (k[k.size() - 2] + k.back());
    k.insert(k.end() - 1, mid);
  } else {
    k.insert(k.begin(), Eigen::Vector2d(0.0, k.front().y()));
  }
}

void ParametersPanel::addSeed(QFormLayout* form) {
  seed_ = new QLineEdit;
  prepare(seed_, params::kSeed, false);
  seed_->setValidator(new QRegularExpressionValidator(QRegularExpression("[0-9]{1,20}"), seed_));
  seed_->setAlignment(Qt::AlignRight);
  auto* reseed = new QToolButton;
  reseed->setText(tr("New"));
  reseed->setToolTip(tr("Draw a new random seed"));
  auto* seedRow = new QHBoxLayout;
  seedRow->addWidget(seed_, 1);
  seedRow->addWidget(reseed);
  form->addRow(tr("Seed"), seedRow);
  fillers_.push_back([this] { seed_->setText(QString::number(document_.seed)); });
  connect(seed_, &QLineEdit::editingFinished, this, [this] {
    bool ok = false;
    const qulonglong value = seed_->text().toULongLong(&ok);
    if (!ok) {
      showMessage(tr("seed: %1 is not an integer in %2; kept %3")
                      .arg(seed_->text(), QString::fromStdString(rangeText(params::kSeed)))
                      .arg(document_.seed));
      seed_->setText(QString::number(document_.seed));
      return;
    }
    edit([value](HairstyleDocument& d) { d.seed = static_cast<std::uint64_t>(value); });
  });
  connect(reseed, &QToolButton::clicked, this, [this] {
    const std::uint64_t value = QRandomGenerator::global()->bounded(1U << 30);
    edit([value](HairstyleDocument& d) { d.seed = value; });
  });
}

void ParametersPanel::alignLabels(QWidget* content) {
  // One label column for every group, so the fields line up down the whole panel.
  int labelWidth = 0;
  const auto forms = content->findChildren<QFormLayout*>();
  for (const QFormLayout* f : forms) {
    for (int row = 0; row < f->rowCount(); ++row) {
      if (QLayoutItem* item = f->itemAt(row, QFormLayout::LabelRole); item && item->widget()) {
        labelWidth = std::max(labelWidth, item->widget()->sizeHint().width());
      }
    }
  }
  for (const QFormLayout* f : forms) {
    for (int row = 0; row < f->rowCount(); ++row) {
      if (QLayoutItem* item = f->itemAt(row, QFormLayout::LabelRole); item && item->widget()) {
        item->widget()->setMinimumWidth(labelWidth);
      }
    }
  }
}

void ParametersPanel::showMessage(const QString& text) {
  message_->setText(text);
  message_->setVisible(!text.isEmpty());
}

QString ParametersPanel::message() const { return message_->text(); }

ParametersPanel::~ParametersPanel() = default;

void ParametersPanel::setDocument(const HairstyleDocument& document) {
  document_ = document;
  filling_ = true;
  // Block every child's signals while the form is filled, so filling never reads as an edit.
  const auto children = findChildren<QWidget*>();
  std::vector<std::unique_ptr<QSignalBlocker>> blockers;
  blockers.reserve(static_cast<std::size_t>(children.size()));
  for (QWidget* child : children) blockers.push_back(std::make_unique<QSignalBlocker>(child));
  for (const auto& fill : fillers_) fill();
  filling_ = false;
  // What core refuses beyond a key's own range (count x strands, the memory budget, a curve
  // shorter than a cell) is said here in one line, not left to a silent failure.
  const auto valid = validateDocument(document_);
  showMessage(valid ? QString() : QString::fromStdString(valid.error().message));
}

void ParametersPanel::edit(const std::function<void(HairstyleDocument&)>& change) {
  if (filling_) return;
  HairstyleDocument edited = document_;
  change(edited);
  if (edited == document_) return;
  document_ = edited;
  // Keep derived displays (the plot, the seed text) in step with the edited copy.
  setDocument(edited);
  emit documentEdited(edited);
}

void ParametersPanel::fillDeviation() {
  const auto& knots = document_.wisps.deviation;
  const QSignalBlocker block(knots_);
  knots_->setRowCount(static_cast<int>(knots.size()));
  for (int row = 0; row < static_cast<int>(knots.size()); ++row) {
    const auto& k = knots[static_cast<std::size_t>(row)];
    for (int column = 0; column < 2; ++column) {
      // Existing items are updated in place: this runs inside the table's itemChanged.
      QTableWidgetItem* item = knots_->item(row, column);
      if (!item) {
        item = new QTableWidgetItem;
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        knots_->setItem(row, column, item);
      }
      item->setText(formatKnot(column == 0 ? k.x() : k.y()));
    }
  }
  static_cast<DeviationPlot*>(plot_)->setKnots(knots);
  // Show the line through the end knots, which is exact when d(s) is a line.
  if (!knots.empty()) {
    const double b = deviationAt(knots, 0.0);
    lineB_->setValue(b);
    lineA_->setValue(deviationAt(knots, 1.0) - b);
  }
}

void ParametersPanel::readDeviationTable() {
  std::vector<Eigen::Vector2d> knots;
  for (int row = 0; row < knots_->rowCount(); ++row) {
    bool okS = false;
    bool okD = false;
    const QTableWidgetItem* s = knots_->item(row, 0);
    const QTableWidgetItem* dv = knots_->item(row, 1);
    const double sv = s ? s->text().toDouble(&okS) : 0.0;
    const double dd = dv ? dv->text().toDouble(&okD) : 0.0;
    if (!okS || !okD) {
      fillDeviation();  // not a number: show the document's knots again
      return;
    }
    knots.emplace_back(sv, dd);
  }
  // Keep the unchanged knots bit-identical: only re-read values whose text was edited.
  const auto& old = document_.wisps.deviation;
  for (std::size_t i = 0; i < knots.size() && i < old.size(); ++i) {
    if (formatKnot(old[i].x()) == formatKnot(knots[i].x())) knots[i].x() = old[i].x();
    if (formatKnot(old[i].y()) == formatKnot(knots[i].y())) knots[i].y() = old[i].y();
  }
  edit([&](HairstyleDocument& d) { d.wisps.deviation = knots; });
}

bool ParametersPanel::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Wheel) {
    auto* widget = qobject_cast<QWidget*>(watched);
    if (widget && !widget->hasFocus()) {
      event->ignore();
      return true;
    }
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace hf::widgets

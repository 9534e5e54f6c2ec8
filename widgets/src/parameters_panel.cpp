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
#include <cmath>
#include <limits>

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

}  // namespace

ParametersPanel::ParametersPanel(QWidget* parent) : QWidget(parent) {
  auto* content = new QWidget;
  auto* column = new QVBoxLayout(content);
  column->setContentsMargins(4, 4, 4, 4);

  // Spin boxes report a value only when editing is finished (Enter, focus out) or on an arrow
  // step, never per keystroke, and ignore the wheel unless focused (the panel scrolls).
  auto prepare = [this](QAbstractSpinBox* box, const char* key, const QString& tip) {
    box->setObjectName(QStringLiteral("param.") + key);
    box->setKeyboardTracking(false);
    box->setFocusPolicy(Qt::StrongFocus);
    box->installEventFilter(this);
    box->setToolTip(tip + QStringLiteral("\n\n") + tr("Document key: %1").arg(key));
    box->setAlignment(Qt::AlignRight);
    // The range's longest text sets the size hint; let the dock be narrower than that.
    box->setMinimumWidth(64);
  };
  using Get = std::function<double(const HairstyleDocument&)>;
  using Set = std::function<void(HairstyleDocument&, double)>;
  // `scale` converts stored units into shown ones (1000: metres shown as millimetres).
  auto addDouble = [&](QFormLayout* form, const char* key, const QString& label, const QString& tip,
                       double lo, double hi, int decimals, double step, double scale,
                       const QString& suffix, Get get, Set set) {
    auto* box = new QDoubleSpinBox;
    prepare(box, key, tip);
    box->setRange(lo, hi);
    box->setDecimals(decimals);
    box->setSingleStep(step);
    if (!suffix.isEmpty()) box->setSuffix(QStringLiteral(" ") + suffix);
    form->addRow(label, box);
    fillers_.push_back([this, box, get, scale] { box->setValue(get(document_) * scale); });
    connect(
        box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
        [this, set, scale](double v) { edit([&](HairstyleDocument& d) { set(d, v / scale); }); });
    return box;
  };
  using GetInt = std::function<int(const HairstyleDocument&)>;
  using SetInt = std::function<void(HairstyleDocument&, int)>;
  auto addInt = [&](QFormLayout* form, const char* key, const QString& label, const QString& tip,
                    int lo, int hi, GetInt get, SetInt set) {
    auto* box = new QSpinBox;
    prepare(box, key, tip);
    box->setRange(lo, hi);
    form->addRow(label, box);
    fillers_.push_back([this, box, get] { box->setValue(get(document_)); });
    connect(box, qOverload<int>(&QSpinBox::valueChanged), this,
            [this, set](int v) { edit([&](HairstyleDocument& d) { set(d, v); }); });
    return box;
  };
  const QString mm = tr("mm");

  // --- Head
  QFormLayout* form = nullptr;
  column->addWidget(group(tr("Head"), &form));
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
  addDouble(
      form, "head.scale", tr("Scale"), tr("Multiplies the mesh file's coordinates to give metres"),
      1e-4, 1000.0, 4, 0.001, 1.0, {}, [](const HairstyleDocument& d) { return d.head.scale; },
      [](HairstyleDocument& d, double v) { d.head.scale = v; });
  addDouble(
      form, "head.scalp.hairline.crown_depth", tr("Crown depth"),
      tr("Hairline rule: faces within this depth below the top of the head are scalp"), 0.1, 1000.0,
      1, 1.0, 1000.0, mm, [](const HairstyleDocument& d) { return d.head.scalp.rule.crownDepth; },
      [](HairstyleDocument& d, double v) { d.head.scalp.rule.crownDepth = v; });
  addDouble(
      form, "head.scalp.hairline.forehead_depth", tr("Forehead depth"),
      tr("Hairline rule: forward-facing faces are scalp only within this depth of the top"), 0.0,
      1000.0, 1, 1.0, 1000.0, mm,
      [](const HairstyleDocument& d) { return d.head.scalp.rule.foreheadDepth; },
      [](HairstyleDocument& d, double v) { d.head.scalp.rule.foreheadDepth = v; });
  addDouble(
      form, "head.scalp.hairline.face_normal_z", tr("Face normal z"),
      tr("Hairline rule: faces whose normal's z exceeds this count as forward-facing"), -1.0, 2.0,
      3, 0.05, 1.0, {}, [](const HairstyleDocument& d) { return d.head.scalp.rule.faceNormalZ; },
      [](HairstyleDocument& d, double v) { d.head.scalp.rule.faceNormalZ = v; });

  // --- Grid
  column->addWidget(group(tr("Grid (§1.2)"), &form));
  addDouble(
      form, "grid.cell", tr("Cell size"),
      tr("Node spacing of the field grid; cost grows with its inverse cube"), 0.5, 100.0, 2, 0.5,
      1000.0, mm, [](const HairstyleDocument& d) { return d.grid.cell; },
      [](HairstyleDocument& d, double v) { d.grid.cell = v; });
  addDouble(
      form, "grid.padding", tr("Padding"),
      tr("Margin around the scalp's bounding box; hair cannot grow beyond the grid"), 0.0, 2000.0,
      1, 5.0, 1000.0, mm, [](const HairstyleDocument& d) { return d.grid.padding; },
      [](HairstyleDocument& d, double v) { d.grid.padding = v; });

  // --- Field
  column->addWidget(group(tr("Field (equations 1, 2)"), &form));
  addDouble(
      form, "field.sigma", tr("Decrease σ"),
      tr("Each diffusion layer scales the mean of its neighbours by σ (equation 1)"), 0.0001, 1.0,
      4, 0.001, 1.0, {}, [](const HairstyleDocument& d) { return d.field.sigma; },
      [](HairstyleDocument& d, double v) { d.field.sigma = v; });
  auto* sampling = new QComboBox;
  sampling->setObjectName("param.field.sampling");
  sampling->addItem(tr("Inverse distance (eq. 2)"), static_cast<int>(Sampling::InverseDistance));
  sampling->addItem(tr("Trilinear"), static_cast<int>(Sampling::Trilinear));
  sampling->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  sampling->setMinimumContentsLength(8);
  sampling->setFocusPolicy(Qt::StrongFocus);
  sampling->installEventFilter(this);
  sampling->setToolTip(
      tr("How v(p) is interpolated from the 8 surrounding nodes\n\nDocument key: field.sampling"));
  form->addRow(tr("Sampling"), sampling);
  fillers_.push_back([this, sampling] {
    sampling->setCurrentIndex(sampling->findData(static_cast<int>(document_.field.sampling)));
  });
  connect(sampling, qOverload<int>(&QComboBox::activated), this, [this, sampling](int) {
    edit([&](HairstyleDocument& d) {
      d.field.sampling = static_cast<Sampling>(sampling->currentData().toInt());
    });
  });
  addDouble(
      form, "field.tie_offset", tr("Tie offset"),
      tr("Height of a ponytail's tie point O above the scalp (§2.1.2)"), 0.0, 1000.0, 1, 1.0,
      1000.0, mm, [](const HairstyleDocument& d) { return d.field.tieOffset; },
      [](HairstyleDocument& d, double v) { d.field.tieOffset = v; });

  // --- Growth
  column->addWidget(group(tr("Growth (§1.2)"), &form));
  addDouble(
      form, "growth.step", tr("Segment l"), tr("Length of each strand segment"), 0.1, 100.0, 2, 0.5,
      1000.0, mm, [](const HairstyleDocument& d) { return d.growth.step; },
      [](HairstyleDocument& d, double v) { d.growth.step = v; });
  addDouble(
      form, "growth.stop", tr("Stop s"),
      tr("Growth stops where |v(p)| < s: larger s, shorter hair"), 0.0, 100.0, 3, 0.01, 1.0, {},
      [](const HairstyleDocument& d) { return d.growth.stop; },
      [](HairstyleDocument& d, double v) { d.growth.stop = v; });
  addInt(
      form, "growth.max_nodes", tr("Max nodes"), tr("Most nodes per strand, root included"), 1,
      100000, [](const HairstyleDocument& d) { return d.growth.maxNodes; },
      [](HairstyleDocument& d, int v) { d.growth.maxNodes = v; });

  // --- Wisps
  column->addWidget(group(tr("Wisps (§1.3)"), &form));
  addInt(
      form, "wisps.count", tr("Wisps K"),
      tr("Scalp regions, each growing one wisp around a master strand"), 1, 100000,
      [](const HairstyleDocument& d) { return d.wisps.count; },
      [](HairstyleDocument& d, int v) { d.wisps.count = v; });
  addInt(
      form, "wisps.strands", tr("Strands N"), tr("Most roots per wisp, master included"), 1, 100000,
      [](const HairstyleDocument& d) { return d.wisps.strands; },
      [](HairstyleDocument& d, int v) { d.wisps.strands = v; });
  addDouble(
      form, "wisps.density", tr("Density"), tr("Fraction of N actually grown"), 0.001, 1.0, 3, 0.05,
      1.0, {}, [](const HairstyleDocument& d) { return d.wisps.density; },
      [](HairstyleDocument& d, double v) { d.wisps.density = v; });
  addInt(
      form, "wisps.length_spread", tr("Length spread L"),
      tr("Member node counts are drawn uniformly from [n - L, n], n the master's"), 0, 100000,
      [](const HairstyleDocument& d) { return d.wisps.lengthSpread; },
      [](HairstyleDocument& d, int v) { d.wisps.lengthSpread = v; });
  addDouble(
      form, "wisps.twist", tr("Twist θ"),
      tr("Rotation of the members about the master, reached at the tip"), -3600.0, 3600.0, 1, 5.0,
      1.0, QStringLiteral("°"), [](const HairstyleDocument& d) { return d.wisps.twist; },
      [](HairstyleDocument& d, double v) { d.wisps.twist = v; });

  // d(s): knots in a table, a line a·s + b, and a plot.
  plot_ = new DeviationPlot;
  auto* deviationLabel = new QLabel(tr("Deviation d(s)"));
  form->addRow(deviationLabel);
  form->addRow(plot_);
  knots_ = new QTableWidget(0, 2);
  knots_->setObjectName("param.wisps.deviation");
  knots_->setHorizontalHeaderLabels({"s", "d"});
  knots_->verticalHeader()->setVisible(false);
  knots_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  knots_->verticalHeader()->setDefaultSectionSize(knots_->fontMetrics().height() + 6);
  knots_->setMaximumHeight(5 * (knots_->fontMetrics().height() + 6) + 4);
  knots_->setSelectionBehavior(QAbstractItemView::SelectRows);
  knots_->setToolTip(
      tr("Knots (s, d): s in [0, 1] strictly ascending, d >= 0; linear between knots\n\nDocument "
         "key: wisps.deviation"));
  form->addRow(knots_);
  connect(knots_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem*) {
    if (!filling_) readDeviationTable();
  });
  auto* addKnot = new QToolButton;
  addKnot->setText(QStringLiteral("+"));
  addKnot->setToolTip(tr("Add a knot"));
  auto* removeKnot = new QToolButton;
  removeKnot->setText(QStringLiteral("−"));
  removeKnot->setToolTip(tr("Remove the selected knot"));
  lineA_ = new QDoubleSpinBox;
  lineB_ = new QDoubleSpinBox;
  for (auto* box : {lineA_, lineB_}) {
    box->setRange(-100.0, 100.0);
    box->setDecimals(3);
    box->setSingleStep(0.1);
    box->setFocusPolicy(Qt::StrongFocus);
    box->installEventFilter(this);
  }
  lineA_->setObjectName("param.wisps.deviation.a");
  lineB_->setObjectName("param.wisps.deviation.b");
  lineA_->setToolTip(tr("Slope a of d(s) = a·s + b"));
  lineB_->setToolTip(tr("Offset b of d(s) = a·s + b"));
  auto* useLine = new QPushButton(tr("Set"));
  useLine->setObjectName("param.wisps.deviation.line");
  useLine->setToolTip(
      tr("Replace the knots by the line d(s) = a·s + b (the paper uses d(s) = s + 1)"));
  for (auto* box : {lineA_, lineB_}) box->setMinimumWidth(56);
  auto* knotRow = new QHBoxLayout;
  knotRow->addWidget(addKnot);
  knotRow->addWidget(removeKnot);
  knotRow->addSpacing(6);
  knotRow->addWidget(new QLabel("a"));
  knotRow->addWidget(lineA_, 1);
  knotRow->addWidget(new QLabel("b"));
  knotRow->addWidget(lineB_, 1);
  knotRow->addWidget(useLine);
  form->addRow(knotRow);
  connect(addKnot, &QToolButton::clicked, this, [this] {
    edit([](HairstyleDocument& d) {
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
    });
  });
  connect(removeKnot, &QToolButton::clicked, this, [this] {
    const int row = knots_->currentRow();
    if (row < 0 || document_.wisps.deviation.size() <= 1) return;
    edit([row](HairstyleDocument& d) { d.wisps.deviation.erase(d.wisps.deviation.begin() + row); });
  });
  connect(useLine, &QPushButton::clicked, this, [this] {
    const double a = lineA_->value();
    const double b = lineB_->value();
    edit([a, b](HairstyleDocument& d) { d.wisps.deviation = {{0.0, b}, {1.0, a + b}}; });
  });
  fillers_.push_back([this] { fillDeviation(); });

  // --- Seed
  column->addWidget(group(tr("Randomness"), &form));
  seed_ = new QLineEdit;
  seed_->setObjectName("param.seed");
  seed_->setValidator(new QRegularExpressionValidator(QRegularExpression("[0-9]{1,20}"), seed_));
  seed_->setAlignment(Qt::AlignRight);
  seed_->setToolTip(
      tr("Seed of every random step (root sampling, member lengths)\n\nDocument key: seed"));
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
      seed_->setText(QString::number(document_.seed));
      return;
    }
    edit([value](HairstyleDocument& d) { d.seed = static_cast<std::uint64_t>(value); });
  });
  connect(reseed, &QToolButton::clicked, this, [this] {
    const std::uint64_t value = QRandomGenerator::global()->bounded(1U << 30);
    edit([value](HairstyleDocument& d) { d.seed = value; });
  });
  column->addStretch(1);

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

  auto* scroll = new QScrollArea;
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(scroll);

  setDocument(document_);
}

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

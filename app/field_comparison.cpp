// SPDX-License-Identifier: GPL-3.0-or-later
#include "field_comparison.h"

#include <QAction>
#include <QComboBox>
#include <QKeySequence>
#include <QMenu>
#include <QtConcurrent/QtConcurrentRun>
#include <exception>
#include <utility>

#include "hf/field/laplace_field.h"
#include "hf/widgets/angle_map.h"
#include "hf/widgets/hair_scene.h"
#include "hf/widgets/hair_viewport.h"
#include "hf/widgets/layers_panel.h"
#include "pipeline_runner.h"

namespace hf::app {

std::shared_ptr<const PipelineResult> laplaceOf(const PipelineResult& a) {
  if (!a.field) return nullptr;
  auto b = std::make_shared<PipelineResult>(a);
  b->field = std::make_shared<const VectorField>(solveLaplaceField(*a.field).field);
  return b;
}

FieldComparison::FieldComparison(widgets::HairViewport& viewport, widgets::LayersPanel& layers,
                                 QObject* parent)
    : QObject(parent),
      viewport_(viewport),
      layers_(layers),
      angles_(std::make_unique<widgets::AngleMapLayer>()),
      runner_(new PipelineRunner(this)) {
  angles_->attach(viewport_.scene().renderer());
  angles_->attachOverlay(viewport_.scene().overlayRenderer());  // seen through the hair
  angles_->setSlice(layers_.sliceAxis(), layers_.slicePosition());

  compare_ = new QAction(tr("Compare &Field Methods"), this);
  compare_->setObjectName("action.compareFields");
  compare_->setCheckable(true);
  compare_->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+B")));
  compare_->setToolTip(tr("Compare the document's field (A, equation 1) with a Laplace solve "
                          "(B): the angle between them on the slice, and B's field and hair"));
  toggle_ = new QAction(tr("Show Field &B"), this);
  toggle_->setObjectName("action.showFieldB");
  toggle_->setCheckable(true);
  toggle_->setEnabled(false);
  toggle_->setShortcut(QKeySequence(QStringLiteral("Ctrl+B")));
  toggle_->setToolTip(tr("Switch the view between field A (the document's) and field B"));

  connect(compare_, &QAction::toggled, this, &FieldComparison::setComparing);
  connect(toggle_, &QAction::toggled, this, &FieldComparison::showOther);
  connect(&layers_, &widgets::LayersPanel::sliceChanged, this, [this](int axis, double fraction) {
    angles_->setSlice(axis, fraction);
    if (comparing()) viewport_.renderNow();
  });
  connect(&watcher_, &QFutureWatcher<std::shared_ptr<const PipelineResult>>::finished, this,
          &FieldComparison::onOtherDone);
  connect(runner_, &PipelineRunner::resultReady, this,
          [this](std::shared_ptr<const PipelineResult> b, const HairstyleDocument& document,
                 double /*wallSeconds*/) {
            if (otherDocument_ && document == *otherDocument_) showOtherResult(std::move(b));
          });
  connect(runner_, &PipelineRunner::failed, this, [this](const QString& message) {
    emit status(tr("Could not compute field B: %1").arg(message), 8000);
  });
}

FieldComparison::~FieldComparison() { watcher_.waitForFinished(); }

void FieldComparison::addActions(QMenu* menu) const {
  menu->addAction(compare_);
  menu->addAction(toggle_);
}

bool FieldComparison::comparing() const noexcept { return compare_->isChecked(); }

bool FieldComparison::busy() const { return watcher_.isRunning() || runner_->busy(); }

void FieldComparison::setResult(std::shared_ptr<const PipelineResult> result,
                                const HairstyleDocument& document,
                                const std::filesystem::path& baseDir) {
  a_ = std::move(result);
  document_ = document;
  baseDir_ = baseDir;
  otherDocument_.reset();
  b_ = nullptr;
  showingOther_ = false;
  {
    const QSignalBlocker block(toggle_);
    toggle_->setChecked(false);
  }
  toggle_->setEnabled(false);
  angles_->setFields(nullptr, nullptr);
  if (comparing()) start();
}

void FieldComparison::setComparing(bool on) {
  if (compare_->isChecked() != on) {
    compare_->setChecked(on);  // comes back here through toggled
    return;
  }
  if (on) {
    // The angle map lies on the slice plane: show the glyphs there too.
    if (auto* mode = layers_.findChild<QComboBox*>(QStringLiteral("glyphs.mode"))) {
      mode->setCurrentIndex(mode->findData(static_cast<int>(widgets::GlyphMode::Slice)));
    }
    angles_->setVisible(true);
    if (b_) {
      toggle_->setEnabled(true);
    } else {
      start();
    }
  } else {
    if (showingOther_) showOther(false);
    angles_->setVisible(false);
    toggle_->setEnabled(false);
  }
  viewport_.renderNow();
}

void FieldComparison::start() {
  if (!a_ || !a_->field) return;
  if (auto other = withOtherFieldMethod(document_)) {
    // The pipeline grows B's hair too; a newer submit replaces a queued one.
    emit status(tr("Computing field B and its hair…"), 0);
    otherDocument_ = *other;
    // B has A's head and grid: it reads and samples neither again.
    runner_->adoptHeadAndSamples(document_.head, baseDir_, a_->head, a_->samples);
    runner_->submit(*other, baseDir_);
    return;
  }
  if (watcher_.isRunning()) {
    restart_ = true;
    return;
  }
  restart_ = false;
  emit status(tr("Computing field B (Laplace solve)…"), 0);
  watcher_.setFuture(QtConcurrent::run([a = a_]() -> std::shared_ptr<const PipelineResult> {
    try {
      return laplaceOf(*a);
    } catch (const std::exception&) {
      return nullptr;
    }
  }));
}

void FieldComparison::onOtherDone() {
  auto b = watcher_.result();
  if (restart_) {
    start();
    return;
  }
  showOtherResult(std::move(b));
}

void FieldComparison::showOtherResult(std::shared_ptr<const PipelineResult> b) {
  if (!comparing() || !a_ || !a_->field) return;
  if (!b || !b->field || b->field->grid.dims != a_->field->grid.dims) {
    emit status(tr("Could not compute field B"), 5000);
    return;
  }
  b_ = std::move(b);
  angles_->setFields(a_->field, b_->field);
  angles_->setVisible(true);
  toggle_->setEnabled(true);
  viewport_.renderNow();
  describe();
  emit otherReady();
}

void FieldComparison::showOther(bool other) {
  if (toggle_->isChecked() != other) {
    toggle_->setChecked(other);  // comes back here through toggled
    return;
  }
  if (other && !b_) {
    const QSignalBlocker block(toggle_);
    toggle_->setChecked(false);
    return;
  }
  if (other == showingOther_) return;
  showingOther_ = other;
  viewport_.showResult(other ? b_ : a_, document_);
  describe();
}

namespace {

/// Mean |v| over the nodes `field` reached.
double meanMagnitude(const VectorField& field) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < field.vectors.size(); ++i) {
    if (field.hops[i] < 0) continue;
    sum += field.vectors[i].cast<double>().norm();
    ++n;
  }
  return n == 0 ? 0.0 : sum / static_cast<double>(n);
}

}  // namespace

void FieldComparison::describe() {
  if (!a_ || !b_ || !a_->field || !b_->field) return;
  const bool regrown = withOtherFieldMethod(document_).has_value();
  emit status(tr("Showing field %1 · angle A–B: mean %2°, max %3° · mean |v|: A (the document's) "
                 "%4, B (the other method) %5%6")
                  .arg(showingOther_ ? QStringLiteral("B") : QStringLiteral("A"))
                  .arg(angles_->meanAngle(), 0, 'f', 1)
                  .arg(angles_->maxAngle(), 0, 'f', 1)
                  .arg(meanMagnitude(*a_->field), 0, 'f', 3)
                  .arg(meanMagnitude(*b_->field), 0, 'f', 3)
                  .arg(regrown ? QString() : tr(" · B is a Laplace solve, with A's hair")),
              0);
}

}  // namespace hf::app

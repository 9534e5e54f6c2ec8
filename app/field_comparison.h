// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <memory>

#include "hf/document/hairstyle_document.h"
#include "hf/pipeline.h"

class QAction;
class QMenu;

namespace hf::widgets {
class AngleMapLayer;
class HairViewport;
class LayersPanel;
}  // namespace hf::widgets

namespace hf::app {

// === The paper's field against a Laplace solve (A/B)

/// \brief The other field method's result for `a`: the same constraints, the field of the
/// other method (here always the Laplace solve of hf/field/laplace_field.h on `a`'s field) and,
/// until the pipeline can switch `field.method`, `a`'s hair.
/// \throws hf::Cancelled never (no progress sink); what solveLaplaceField throws.
std::shared_ptr<const PipelineResult> otherMethodResult(const PipelineResult& a);

/// \brief The A/B view of issue 11 §3: the document's field (A) against the other method's (B).
///
/// View ▸ Compare Field Methods turns it on: B is computed off the GUI thread for every result
/// shown, the angle between A and B per node is drawn on the field panel's slice plane as a
/// colour map with its colour bar (the glyphs switch to the slice), and View ▸ Show Field B
/// toggles the viewport between A's and B's field and hair. A new result always comes up as A.
/// View state only: it never changes the document.
class FieldComparison : public QObject {
  Q_OBJECT

 public:
  /// \brief Compares on `viewport`, following `layers`' slice; both outlive this object.
  FieldComparison(widgets::HairViewport& viewport, widgets::LayersPanel& layers,
                  QObject* parent = nullptr);
  ~FieldComparison() override;

  /// \brief Adds the two actions to `menu`.
  void addActions(QMenu* menu) const;
  /// \brief "Compare Field Methods" (Ctrl+Shift+B), checkable.
  QAction* compareAction() const noexcept { return compare_; }
  /// \brief "Show Field B" (Ctrl+B), checkable, enabled once B is ready.
  QAction* toggleAction() const noexcept { return toggle_; }

  /// \brief A new result is on screen (as A); B is recomputed when comparing.
  void setResult(std::shared_ptr<const PipelineResult> result, const HairstyleDocument& document);
  /// \brief Turns the comparison on or off (as the compare action does).
  void setComparing(bool on);
  bool comparing() const noexcept;
  /// \brief Shows B (true) or A on the viewport (as the toggle action does); no effect without B.
  void showOther(bool other);
  /// \brief Whether the viewport shows B.
  bool showingOther() const noexcept { return showingOther_; }
  /// \brief The document's result (A), and the other method's (B, null until computed).
  std::shared_ptr<const PipelineResult> result() const { return a_; }
  std::shared_ptr<const PipelineResult> other() const { return b_; }
  /// \brief The angle map on the slice.
  const widgets::AngleMapLayer& angleMap() const noexcept { return *angles_; }
  /// \brief Whether B is being computed.
  bool busy() const;

 signals:
  /// \brief B is ready and the angle map drawn.
  void otherReady();
  /// \brief A line for the status bar.
  void status(const QString& message, int milliseconds);

 private:
  void start();
  void onOtherDone();
  void describe();

  widgets::HairViewport& viewport_;
  widgets::LayersPanel& layers_;
  std::unique_ptr<widgets::AngleMapLayer> angles_;
  QAction* compare_ = nullptr;
  QAction* toggle_ = nullptr;
  std::shared_ptr<const PipelineResult> a_, b_;
  HairstyleDocument document_;
  QFutureWatcher<std::shared_ptr<const PipelineResult>> watcher_;
  bool showingOther_ = false;
  bool restart_ = false;  // a newer result arrived while B was computed
};

}  // namespace hf::app

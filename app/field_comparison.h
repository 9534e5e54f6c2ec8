// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <filesystem>
#include <memory>
#include <optional>
#include <type_traits>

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

class PipelineRunner;

/// \brief `document` with the other `field.method` ("propagation" <-> "laplace"), or nullopt
/// while the document has no `field.method` (the key is being added to core).
///
/// A template only so that this file builds both before and after `FieldSpec::method` exists;
/// once it does, B is the pipeline's own run of this document (with its hair).
template <class Document>
std::optional<Document> withOtherFieldMethod(const Document& document) {
  if constexpr (requires { document.field.method; }) {
    using Method = std::remove_cvref_t<decltype(document.field.method)>;
    Document other = document;
    other.field.method =
        document.field.method == Method::Propagation ? Method::Laplace : Method::Propagation;
    return other;
  } else {
    return std::nullopt;
  }
}

/// \brief B without `field.method`: `a` with its field replaced by the Laplace solve of
/// hf/field/laplace_field.h (same constraints and reach), and `a`'s hair.
/// \throws what solveLaplaceField throws.
std::shared_ptr<const PipelineResult> laplaceOf(const PipelineResult& a);

/// \brief The A/B view of issue 11 §3: the document's field (A) against the other method's (B).
///
/// View ▸ Compare Field Methods turns it on: B is computed off the GUI thread for every result
/// shown (the document run again with the other `field.method` on a second `PipelineRunner`,
/// whose cache keeps head, samples and constraints from one B run to the next; `laplaceOf`
/// until documents have `field.method`), the angle between A and B per node is drawn on the field panel's slice plane as a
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
  /// Relative paths of `document` are resolved in `baseDir`.
  void setResult(std::shared_ptr<const PipelineResult> result, const HairstyleDocument& document,
                 const std::filesystem::path& baseDir);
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
  void showOtherResult(std::shared_ptr<const PipelineResult> b);
  void describe();

  widgets::HairViewport& viewport_;
  widgets::LayersPanel& layers_;
  std::unique_ptr<widgets::AngleMapLayer> angles_;
  QAction* compare_ = nullptr;
  QAction* toggle_ = nullptr;
  std::shared_ptr<const PipelineResult> a_, b_;
  HairstyleDocument document_;
  std::filesystem::path baseDir_;
  std::optional<HairstyleDocument> otherDocument_;  // the B run awaited
  PipelineRunner* runner_ = nullptr;
  QFutureWatcher<std::shared_ptr<const PipelineResult>> watcher_;
  bool showingOther_ = false;
  bool restart_ = false;  // a newer result arrived while B was computed
};

}  // namespace hf::app

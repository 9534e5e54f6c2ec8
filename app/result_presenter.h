// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <memory>
#include <vector>

#include "hf/document/hairstyle_document.h"
#include "hf/pipeline.h"
#include "hf/strands/curve_fidelity.h"

class QLabel;

namespace hf::widgets {
class CurvesPanel;
class EditsPanel;
class HairViewport;
class LayersPanel;
class StatisticsPanel;
class WispsPanel;
}  // namespace hf::widgets

namespace hf::app {

class DocumentSession;

// === The result on screen

/// \brief The result on screen and the document it was computed for (possibly older than the
/// document being edited).
struct ShownResult {
  std::shared_ptr<const PipelineResult> result;  ///< null before the first successful run
  HairstyleDocument document;                    ///< the document `result` is of
  std::vector<CurveFidelity> fidelity;           ///< how well `result` reproduced each curve

  /// \brief Whether the head on screen is the edited document's (strokes can be checked on it).
  bool headIsCurrent(const HairstyleDocument& edited) const {
    return result && result->head && document.head == edited.head;
  }
};

/// \brief What happens on screen when a result arrives: the viewport shows it (framed from the
/// front after a new document or head), the curves, edits, wisps and statistics panels follow,
/// the curves hidden or selected in the curves panel stay so, the layers panel's fill-layer
/// slider spans the field's layers, and the status bar's summary counts strands and nodes.
class ResultPresenter : public QObject {
  Q_OBJECT

 public:
  /// \brief The widgets a result reaches; none but `layers` may be null, all outlive the
  /// presenter.
  struct Targets {
    widgets::HairViewport* viewport = nullptr;
    widgets::CurvesPanel* curves = nullptr;
    widgets::EditsPanel* edits = nullptr;
    widgets::WispsPanel* wisps = nullptr;
    widgets::StatisticsPanel* statistics = nullptr;
    QLabel* summary = nullptr;
    widgets::LayersPanel* layers = nullptr;  ///< its fill-layer slider follows the field
  };

  /// \brief Presents results of `session`'s documents on `targets`.
  ResultPresenter(const DocumentSession& session, Targets targets, QObject* parent = nullptr);

  /// \brief The result on screen.
  const ShownResult& shown() const noexcept { return shown_; }
  /// \brief Shows `result` of `document`, which ran in `wallSeconds`.
  /// \throws what the panels throw (the window catches).
  void present(std::shared_ptr<const PipelineResult> result, const HairstyleDocument& document,
               double wallSeconds);
  /// \brief Frames the next result from the front (after a new document or head).
  void frameNextResult() noexcept { frameNext_ = true; }
  /// \brief The curves panel lists the edited document's curves; those unchanged since the
  /// result on screen show their fitted geometry and fidelity.
  void refreshCurves();
  /// \brief The edits panel lists the edited document's edits, with the reports of the result
  /// on screen when it is of this very document.
  void refreshEdits();
  /// \brief "N strands · M nodes · T ms" for `result`.
  static QString summary(const PipelineResult& result, double wallSeconds);

 private:
  const DocumentSession& session_;
  Targets targets_;
  ShownResult shown_;
  bool frameNext_ = true;
};

}  // namespace hf::app

// SPDX-License-Identifier: GPL-3.0-or-later
#include "result_presenter.h"

#include <QCoreApplication>
#include <QLabel>
#include <QLocale>
#include <utility>

#include "document_session.h"
#include "hf/field/fill_layers.h"
#include "hf/io/report.h"
#include "hf/widgets/curves_panel.h"
#include "hf/widgets/edits_panel.h"
#include "hf/widgets/hair_viewport.h"
#include "hf/widgets/layers_panel.h"
#include "hf/widgets/statistics_panel.h"
#include "hf/widgets/wisps_panel.h"

namespace hf::app {

ResultPresenter::ResultPresenter(const DocumentSession& session, Targets targets, QObject* parent)
    : QObject(parent), session_(session), targets_(targets) {}

void ResultPresenter::present(std::shared_ptr<const PipelineResult> result,
                              const HairstyleDocument& document, double wallSeconds) {
  shown_.result = std::move(result);
  shown_.document = document;
  shown_.fidelity = curveFidelityOf(*shown_.result);
  const PipelineResult& shown = *shown_.result;
  targets_.viewport->showResult(shown_.result, document);
  if (frameNext_) {
    targets_.viewport->setView("front");
    frameNext_ = false;
  }
  refreshCurves();
  refreshEdits();
  targets_.wisps->setWisps(shown);
  targets_.wisps->setSelection(targets_.viewport->selection());
  const int curves = shown.curves ? static_cast<int>(shown.curves->size()) : 0;
  for (int i = 0; i < curves; ++i) {
    if (targets_.curves->curveHidden(i)) targets_.viewport->setCurveHidden(i, true);
  }
  const int selected = targets_.curves->currentCurve();
  targets_.viewport->highlightCurve(selected < curves ? selected : -1);
  targets_.statistics->setResult(shown, wallSeconds);
  targets_.summary->setText(summary(shown, wallSeconds));
  // Last: a slider that no longer fits moves, and its layer reaches the viewport and the plot.
  if (targets_.layers != nullptr) {
    targets_.layers->setFillLayerCount(
        shown.field ? static_cast<int>(fillLayers(*shown.field).size()) : 0);
  }
}

QString ResultPresenter::summary(const PipelineResult& result, double wallSeconds) {
  const std::size_t strands = (result.masters ? result.masters->strandCount() : 0) +
                              (result.members ? result.members->strandCount() : 0);
  const std::size_t nodes = (result.masters ? result.masters->pointCount() : 0) +
                            (result.members ? result.members->pointCount() : 0);
  return QCoreApplication::translate("hf::app::MainWindow", "%1 strands · %2 nodes · %3 ms")
      .arg(QLocale().toString(static_cast<qulonglong>(strands)),
           QLocale().toString(static_cast<qulonglong>(nodes)))
      .arg(1000.0 * wallSeconds, 0, 'f', 0);
}

void ResultPresenter::refreshCurves() {
  const HairstyleDocument& document = session_.document();
  std::vector<const CurveGeometry*> fitted(document.curves.size(), nullptr);
  if (shown_.result && shown_.result->curves) {
    const auto& geometry = *shown_.result->curves;
    for (std::size_t i = 0;
         i < fitted.size() && i < geometry.size() && i < shown_.document.curves.size(); ++i) {
      if (shown_.document.curves[i] == document.curves[i]) fitted[i] = &geometry[i];
    }
  }
  targets_.curves->setCurves(document.curves, fitted, shown_.fidelity);
}

void ResultPresenter::refreshEdits() {
  const HairstyleDocument& document = session_.document();
  const bool current =
      shown_.result && shown_.result->editReports && shown_.document == document;
  targets_.edits->setEdits(document.edits,
                           current ? *shown_.result->editReports : std::vector<EditReport>{});
}

}  // namespace hf::app

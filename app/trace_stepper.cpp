// SPDX-License-Identifier: GPL-3.0-or-later
#include "trace_stepper.h"

#include <algorithm>
#include <exception>
#include <utility>

#include "hf/pipeline_trace.h"
#include "hf/widgets/hair_viewport.h"
#include "hf/widgets/trace_inspector.h"
#include "hf/widgets/trace_view.h"

namespace hf::app {

TraceStepper::TraceStepper(widgets::HairViewport& viewport, widgets::TraceInspector& inspector,
                           QObject* parent)
    : QObject(parent),
      viewport_(viewport),
      inspector_(inspector),
      view_(std::make_unique<widgets::TraceView>(viewport.renderWindow(),
                                                 viewport.scene().renderer())) {
  connect(&inspector_, &widgets::TraceInspector::firstRequested, this, &TraceStepper::first);
  connect(&inspector_, &widgets::TraceInspector::previousRequested, this, &TraceStepper::previous);
  connect(&inspector_, &widgets::TraceInspector::nextRequested, this, &TraceStepper::next);
  connect(&inspector_, &widgets::TraceInspector::lastRequested, this, &TraceStepper::last);
}

TraceStepper::~TraceStepper() = default;

void TraceStepper::shutdown() {
  trace_ = nullptr;
  result_ = nullptr;
  view_.reset();
}

bool TraceStepper::traceWisp(std::int32_t wisp) {
  if (!retrace(wisp, 0, true)) return false;
  const std::size_t n = stepCount();
  emit status(tr("Tracing the master of wisp %1: %2 steps; ] next, [ previous, { first, } last")
                  .arg(wisp)
                  .arg(n),
              8000);
  return true;
}

bool TraceStepper::retrace(std::int32_t wisp, std::size_t step, bool report) {
  if (!view_) return false;
  const auto result = viewport_.result();
  try {
    if (!result || !result->field || !result->regions || !result->grownMasters) {
      if (report) emit error(tr("Trace: nothing generated yet"));
      return false;
    }
    if (wisp < 0) {
      if (report) {
        emit error(
            tr("Trace: pick a master first (Pick tool, I) or select a wisp in the Wisps "
               "panel"));
      }
      return false;
    }
    auto traced = hf::traceWisp(*result, static_cast<std::size_t>(wisp));
    if (!traced) {
      if (report) emit error(QString::fromStdString(traced.error().message));
      return false;
    }
    if (traced->trace.steps.empty()) {
      if (report) emit error(tr("Trace: wisp %1's master has no node").arg(wisp));
      return false;
    }
    const bool newWisp = wisp != wisp_;
    result_ = result;
    trace_ = std::make_shared<const GrowthTrace>(std::move(traced->trace));
    gathered_ = traced->gathered;
    wisp_ = wisp;
    step_ = std::min(step, trace_->steps.size() - 1);
    view_->setTrace(trace_, result->field->grid.cell);
    zoomNext_ = newWisp;
    show();
    if (newWisp) emit wispChanged(wisp_);
    return true;
  } catch (const std::exception& e) {
    if (report) emit error(tr("Trace: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
}

void TraceStepper::stop() {
  const bool was = active();
  trace_ = nullptr;
  result_ = nullptr;
  wisp_ = -1;
  step_ = 0;
  gathered_ = false;
  if (!view_) return;
  view_->clear();
  inspector_.clear();
  viewport_.renderNow();
  if (was) emit wispChanged(-1);
}

void TraceStepper::next() {
  if (active() && step_ + 1 < stepCount()) setStep(step_ + 1);
}

void TraceStepper::previous() {
  if (active() && step_ > 0) setStep(step_ - 1);
}

void TraceStepper::first() { setStep(0); }

void TraceStepper::last() {
  if (active()) setStep(stepCount() - 1);
}

void TraceStepper::setStep(std::size_t step) {
  if (!active()) return;
  step_ = std::min(step, stepCount() - 1);
  show();
}

void TraceStepper::resultShown() {
  if (!active() || viewport_.result() == result_) return;
  if (!retrace(wisp_, step_, false)) stop();
}

void TraceStepper::show() {
  view_->setStep(step_);
  // The camera follows the node; a new wisp is first zoomed in to a dozen cells.
  view_->centreCamera(viewport_.scene().renderer(), zoomNext_);
  zoomNext_ = false;
  inspector_.showStep(*trace_, step_, wisp_, result_->field->grid);
  viewport_.renderNow();
  emit stepChanged(step_);
}

}  // namespace hf::app

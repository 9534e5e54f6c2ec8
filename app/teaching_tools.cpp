// SPDX-License-Identifier: GPL-3.0-or-later
#include "teaching_tools.h"

#include <QMainWindow>
#include <QStatusBar>

#include "reference_fit.h"
#include "reference_menu.h"
#include "trace_menu.h"
#include "trace_stepper.h"
#include "window_actions.h"

namespace hf::app {

void TeachingTools::resultShown(const HairstyleDocument& document,
                                const std::shared_ptr<const PipelineResult>& result) const {
  referenceFit->resultShown(document, result);
  traceStepper->resultShown();
}

void TeachingTools::shutdown() const {
  if (traceStepper != nullptr) traceStepper->shutdown();
}

TeachingTools createTeachingTools(DocumentSession& session, const ShownResult& shown,
                                  const WindowActions& actions, widgets::HairViewport* viewport,
                                  widgets::TraceInspector* inspector, QDockWidget* traceDock,
                                  QMainWindow* window, const TeachingMessages& messages) {
  TeachingTools tools;
  tools.referenceFit = new ReferenceFit(session, shown, window);
  tools.referenceMenu = new ReferenceMenu(
      *tools.referenceFit, {actions.openReference, actions.fitReference, actions.closeReference},
      viewport, window->statusBar(), window);
  tools.traceStepper = new TraceStepper(*viewport, *inspector, window);
  tools.traceMenu = new TraceMenu(*tools.traceStepper,
                                  {actions.traceStart, actions.traceNext, actions.tracePrevious,
                                   actions.traceFirst, actions.traceLast, actions.traceStop},
                                  viewport, traceDock, window);
  QObject::connect(tools.referenceFit, &ReferenceFit::error, window, messages.error);
  QObject::connect(tools.referenceFit, &ReferenceFit::fileError, window, messages.fileError);
  QObject::connect(tools.referenceFit, &ReferenceFit::status, window, messages.status);
  QObject::connect(tools.traceStepper, &TraceStepper::error, window, messages.error);
  QObject::connect(tools.traceStepper, &TraceStepper::status, window, messages.status);
  return tools;
}

}  // namespace hf::app

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <functional>
#include <memory>

#include "hf/document/hairstyle_document.h"
#include "hf/pipeline.h"

class QDockWidget;
class QMainWindow;

namespace hf::widgets {
class HairViewport;
class TraceInspector;
}  // namespace hf::widgets

namespace hf::app {

class DocumentSession;
class ReferenceFit;
class ReferenceMenu;
class TraceMenu;
class TraceStepper;
struct ShownResult;
struct WindowActions;

// === Issue 11's tools in the window: reference strands and fit (§4), growth trace (§2)

/// \brief The objects behind the reference and trace actions, owned by the window.
struct TeachingTools {
  ReferenceFit* referenceFit = nullptr;
  ReferenceMenu* referenceMenu = nullptr;
  TraceStepper* traceStepper = nullptr;
  TraceMenu* traceMenu = nullptr;

  /// \brief A result of `document` is on screen: the fit measures, the trace follows.
  void resultShown(const HairstyleDocument& document,
                   const std::shared_ptr<const PipelineResult>& result) const;
  /// \brief Before the window's widgets go: the trace leaves the viewport's render window.
  void shutdown() const;
};

/// \brief Where the tools' messages go (the window's status bar and message boxes).
struct TeachingMessages {
  std::function<void(const QString&)> error;
  std::function<void(const QString& title, const QString& message)> fileError;
  std::function<void(const QString& message, int milliseconds)> status;
};

/// \brief Creates the tools on `window` and connects them to `actions` (reference and trace
/// actions), `viewport` (reference layer, trace view, selection), `inspector` in `traceDock`,
/// and `messages`.
TeachingTools createTeachingTools(DocumentSession& session, const ShownResult& shown,
                                  const WindowActions& actions, widgets::HairViewport* viewport,
                                  widgets::TraceInspector* inspector, QDockWidget* traceDock,
                                  QMainWindow* window, const TeachingMessages& messages);

}  // namespace hf::app

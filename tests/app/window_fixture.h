// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the QtTest classes that drive the real main window on a small example.
#pragma once

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QString>

#include "hf/io/document_io.h"
#include "main_window.h"
#include "pipeline_runner.h"

namespace hf::test {

/// \brief Writes Fig. 10's example with `wisps` wisps of `strands` strands to `folder`/small.json;
/// returns its path, or an empty string when the example cannot be read or written.
inline QString writeSmallExample(const QString& folder, int wisps, int strands) {
  auto example = readDocument(
      QDir(QStringLiteral(HF_TEST_DATA_DIR)).filePath("styles/fig10_straight.json").toStdString());
  if (!example) return {};
  example->wisps.count = wisps;
  example->wisps.strands = strands;
  const QString path = QDir(folder).filePath("small.json");
  return writeDocument(*example, path.toStdString()) ? path : QString();
}

/// \brief Waits until `window`'s runner is idle (at most `timeoutMs`); false on timeout.
inline bool settleRunner(app::MainWindow& window, int timeoutMs) {
  QSignalSpy finished(window.runner(), &app::PipelineRunner::finished);
  QElapsedTimer clock;
  clock.start();
  while (window.runner()->busy()) {
    const int left = timeoutMs - static_cast<int>(clock.elapsed());
    if (left <= 0 || !finished.wait(left)) return !window.runner()->busy();
  }
  QCoreApplication::processEvents();
  return true;
}

}  // namespace hf::test

// SPDX-License-Identifier: GPL-3.0-or-later
// What the widget tests share: the process's one QApplication and a fixture that shows a panel.
#pragma once

#include <gtest/gtest.h>
#include <QApplication>
#include <QSurfaceFormat>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>

#include <memory>

#include "hf/widgets/virtual_display.h"

namespace hf::test {

/// The process's QApplication, made on first use with VTK's surface format (as the GUI does).
inline QApplication& application() {
  if (auto* app = qobject_cast<QApplication*>(QCoreApplication::instance())) return *app;
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  static int argc = 1;
  static char name[] = "hf_widgets_tests";
  static char* argv[] = {name, nullptr};
  static auto* app = new QApplication(argc, argv);
  return *app;
}

/// A `Panel` shown at `kWidth` x `kHeight` and exposed; the test skips without an X display.
template <class Panel, int kWidth, int kHeight>
class PanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!hf::widgets::hasReachableDisplay()) GTEST_SKIP() << "no X display";
    application();
    panel_ = std::make_unique<Panel>();
    panel_->resize(kWidth, kHeight);
    panel_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(panel_.get()));
  }

  std::unique_ptr<Panel> panel_;
};

}  // namespace hf::test

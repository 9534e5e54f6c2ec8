// SPDX-License-Identifier: GPL-3.0-or-later
// hf_app_tests [Class [QtTest arguments]]: runs the QtTest class `Class` (with QtTest's own
// arguments, e.g. one test function), or every registered class when no class is named.
#include <QVTKOpenGLNativeWidget.h>

#include <QApplication>
#include <QStandardPaths>
#include <QStringList>
#include <QSurfaceFormat>
#include <QTest>
#include <cstdio>
#include <vector>

#include "app/app_test.h"
#include "hf/widgets/virtual_display.h"

namespace hf::test {

std::map<QString, AppTestFactory>& appTests() {
  static std::map<QString, AppTestFactory> tests;
  return tests;
}

bool haveDisplay() {
  return !qEnvironmentVariableIsEmpty("DISPLAY") && hf::widgets::hasReachableDisplay();
}

}  // namespace hf::test

int main(int argc, char** argv) {
  if (!hf::test::haveDisplay()) qputenv("QT_QPA_PLATFORM", "offscreen");  // display tests skip
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication application(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("HairFlowTests"));
  QApplication::setApplicationName(QStringLiteral("hf_app_tests"));
  QStandardPaths::setTestModeEnabled(true);  // settings and recent files stay out of the user's
  const auto& tests = hf::test::appTests();
  if (argc > 1 && tests.count(QString::fromLocal8Bit(argv[1])) != 0) {
    // QtTest sees the program name and the arguments after the class.
    std::vector<char*> rest{argv[0]};
    for (int i = 2; i < argc; ++i) rest.push_back(argv[i]);
    const auto test = tests.at(QString::fromLocal8Bit(argv[1]))();
    return QTest::qExec(test.get(), static_cast<int>(rest.size()), rest.data());
  }
  if (argc > 1 && argv[1][0] != '-') {
    std::fprintf(stderr, "hf_app_tests: no test class %s\n", argv[1]);
    return 2;
  }
  int failures = 0;
  for (const auto& [name, factory] : tests) {
    const auto test = factory();
    failures += QTest::qExec(test.get(), argc, argv);
  }
  return failures;
}

// SPDX-License-Identifier: GPL-3.0-or-later
// The application test binary holds several QtTest classes; each registers itself here and
// app_test_main.cpp runs one class (`hf_app_tests <Class> [QtTest arguments]`) or all of them.
// CTest runs every test function as its own test (tests/app/CMakeLists.txt), so a function
// that skips (no X display) is reported as skipped.
#pragma once

#include <QObject>
#include <QString>
#include <functional>
#include <map>
#include <memory>

namespace hf::test {

using AppTestFactory = std::function<std::unique_ptr<QObject>()>;

/// Every registered test class by name.
std::map<QString, AppTestFactory>& appTests();

/// Whether an X display is reachable (the viewport's OpenGL needs one).
bool haveDisplay();

struct AppTestRegistration {
  AppTestRegistration(const char* name, AppTestFactory factory) {
    appTests().emplace(QString::fromLatin1(name), std::move(factory));
  }
};

}  // namespace hf::test

/// Registers QtTest class `Class` (a QObject with a default constructor).
#define HF_APP_TEST(Class)                                                              \
  static const hf::test::AppTestRegistration hf_app_test_registration_##Class(#Class, [] { \
    return std::unique_ptr<QObject>(std::make_unique<Class>());                          \
  })

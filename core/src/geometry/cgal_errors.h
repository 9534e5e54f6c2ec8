// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// CGAL failures as one-line hf exceptions (geometry module only, where CGAL lives).

#include <CGAL/assertions.h>
#include <CGAL/exceptions.h>

#include <string>

#include "hf/error_text.h"
#include "hf/exception.h"

namespace hf::detail {

/// \brief Replaces CGAL's error and warning handlers, which print five lines to stderr before a
/// failed precondition throws (or a warning continues), with silent ones: what the user sees is
/// the one-line message of the hf exception rethrowCgal makes. CGAL's handlers are process-wide;
/// they are installed once, on the first use of CGAL by core.
inline void installCgalHandlers() {
  static const bool installed = [] {
    CGAL::set_error_handler([](const char*, const char*, const char*, int, const char*) {});
    CGAL::set_warning_handler([](const char*, const char*, const char*, int, const char*) {});
    return true;
  }();
  (void)installed;
}

/// \brief CGAL's failure as one line: "<what>: CGAL precondition failed: <expression> (<message>)"
/// (its own what() spans four lines).
[[noreturn]] inline void rethrowCgal(const CGAL::Failure_exception& e, const std::string& what) {
  std::string text = what + ": CGAL " + e.library() + " check failed";
  if (!e.expression().empty()) text += ": " + e.expression();
  if (!e.message().empty()) text += " (" + e.message() + ")";
  throw InvalidInput(printable(text));
}

}  // namespace hf::detail

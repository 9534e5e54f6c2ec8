// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdio>
#include <cstdlib>

/// \brief Checks an internal invariant (a bug if it fails); compiled out when NDEBUG is set
/// unless HF_ENABLE_ASSERTS is defined. Never use it for user input.
#if !defined(NDEBUG) || defined(HF_ENABLE_ASSERTS)
#define HF_ASSERT(cond, message)                                                        \
  do {                                                                                  \
    if (!(cond)) {                                                                      \
      std::fprintf(stderr, "%s:%d: HF_ASSERT(%s) failed: %s\n", __FILE__, __LINE__, #cond, \
                   message);                                                            \
      std::abort();                                                                     \
    }                                                                                   \
  } while (false)
#else
#define HF_ASSERT(cond, message) \
  do {                           \
    (void)sizeof(cond);          \
  } while (false)
#endif

# SPDX-License-Identifier: GPL-3.0-or-later
# Our warning flags, as an INTERFACE target linked PRIVATE by our own targets only.
add_library(hf_warnings INTERFACE)
if(MSVC)
  target_compile_options(hf_warnings INTERFACE /W4)
else()
  target_compile_options(hf_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
endif()
if(HF_WARNINGS_AS_ERRORS)
  target_compile_options(hf_warnings INTERFACE $<IF:$<CXX_COMPILER_ID:MSVC>,/WX,-Werror>)
endif()

# SPDX-License-Identifier: GPL-3.0-or-later
# Runs COMMAND (a ;-list) and passes when it exits with status 1 and prints exactly one line on
# stderr matching EXPECT: the command line's contract for user errors.
#   cmake -DCOMMAND="hairflow;render;doc.json;--view;diagonal" -DEXPECT="--view" -P cli_expect_error.cmake
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_QUIET)
string(REGEX REPLACE "\n$" "" line "${err}")
if(NOT status EQUAL 1)
  message(FATAL_ERROR "exit status ${status}, expected 1; stderr: ${err}")
endif()
if(line MATCHES "\n" OR line STREQUAL "")
  message(FATAL_ERROR "expected one line on stderr, got: ${err}")
endif()
if(NOT line MATCHES "${EXPECT}")
  message(FATAL_ERROR "stderr does not match '${EXPECT}': ${line}")
endif()

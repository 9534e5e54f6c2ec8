# SPDX-License-Identifier: GPL-3.0-or-later
# ctest python.install_imports: installs the python component of BUILD into PREFIX, then imports
# the module from there (and only there) with PYTHON and grows a small hairstyle.
# (Python statements are separated by newlines: a ';' would split the CMake argument.)
# Usage: cmake -DBUILD=... -DPREFIX=... -DSITE=... -DPYTHON=... -DDOCUMENT=... -P install_test.cmake
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${PREFIX}" --component python
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${status})")
endif()
if(IS_ABSOLUTE "${SITE}")
  set(site "${SITE}")
else()
  set(site "${PREFIX}/${SITE}")
endif()
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env "PYTHONPATH=${site}" "${PYTHON}" -c
          "import hairflow\nassert hairflow.__file__.startswith('${site}'), hairflow.__file__\nr = hairflow.generate('${DOCUMENT}', wisps=4, strands=2)\nassert len(r.strands) == 8\nprint('imported', hairflow.__file__)"
  WORKING_DIRECTORY "${PREFIX}"  # not the build folder, whose module python -c would see first
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the installed module did not import and run (${status})")
endif()

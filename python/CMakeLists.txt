# SPDX-License-Identifier: GPL-3.0-or-later
# The `hairflow` Python module: core results as numpy arrays (pybind11). Import it from the build
# tree with PYTHONPATH=<build>/python.
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "HF_BUILD_PYTHON needs pybind11 (Debian: pybind11-dev) and Python 3 headers "
                      "(python3-dev); configure with -DHF_BUILD_PYTHON=OFF to build without the module")
endif()

# NO_EXTRAS: no link-time optimisation or stripping (build time on small machines); the
# symbols stay hidden.
pybind11_add_module(hf_python MODULE NO_EXTRAS hairflow_module.cpp fit_bindings.cpp fit_bindings.h
                    trace_bindings.cpp trace_bindings.h)
set_target_properties(hf_python PROPERTIES
  OUTPUT_NAME hairflow
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(hf_python PRIVATE hf::core hf_warnings)
target_compile_features(hf_python PRIVATE cxx_std_20)

# Debian's python3 reads <prefix>/lib/python3/dist-packages for /usr and
# <prefix>/lib/python3.X/dist-packages for /usr/local (the default prefix).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(hf_python_dir "lib/python3/dist-packages")
else()
  set(hf_python_dir "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
endif()
set(HF_PYTHON_INSTALL_DIR "${hf_python_dir}" CACHE STRING
    "Folder (relative to the install prefix, or absolute) cmake --install puts the hairflow module in")
install(TARGETS hf_python LIBRARY DESTINATION ${HF_PYTHON_INSTALL_DIR} COMPONENT python)

if(HF_BUILD_TESTS)
  # The tests need numpy and pytest (Debian: python3-numpy, python3-pytest), the example
  # matplotlib (python3-matplotlib), all for the interpreter the module is built for.
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, pytest, matplotlib"
                  RESULT_VARIABLE hf_python_test_deps OUTPUT_QUIET ERROR_QUIET)
  if(NOT hf_python_test_deps EQUAL 0)
    message(WARNING "${Python3_EXECUTABLE} cannot import numpy, pytest and matplotlib: the Python "
                    "tests are not registered (scripts/install-deps.sh installs them)")
    return()
  endif()
  set(hf_python_env
    "PYTHONPATH=$<TARGET_FILE_DIR:hf_python>"
    "PYTHONDONTWRITEBYTECODE=1"
    "MPLBACKEND=Agg")
  if(TARGET hairflow)
    # The tests compare messages and files with the CLI's when they know where it is.
    list(APPEND hf_python_env "HF_CLI=$<TARGET_FILE:hairflow>")
  endif()
  foreach(name generate arrays errors export fit layers trace field_method)
    add_test(NAME python.${name}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${name}.py)
    set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT "${hf_python_env}")
  endforeach()
  add_test(NAME python.install_imports
    COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install_test
            -DSITE=${HF_PYTHON_INSTALL_DIR} -DPYTHON=${Python3_EXECUTABLE}
            -DDOCUMENT=${PROJECT_SOURCE_DIR}/data/styles/fig10_straight.json
            -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
  set_tests_properties(python.install_imports PROPERTIES LABELS python)
  add_test(NAME python.example_field_slice
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/field_slice.py
            ${CMAKE_CURRENT_BINARY_DIR}/field_slice.png)
  set_tests_properties(python.example_field_slice PROPERTIES LABELS python ENVIRONMENT "${hf_python_env}")
  # docs/lesson.md's first exercise: it asserts that no master grows past equation (1)'s bound.
  add_test(NAME python.lesson_exercise_sigma
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/lesson/exercise_sigma.py)
  set_tests_properties(python.lesson_exercise_sigma PROPERTIES LABELS python ENVIRONMENT "${hf_python_env}")
endif()

# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.21...3.25)
# C is needed by VTK's config (its MPI target probes the C compiler).
project(HairFlow VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Sketch-based vector-field hairstyling (Wang, Sun and Zhang 2009)")

option(HF_BUILD_WIDGETS "Build the Qt5/VTK widgets layer" ON)
option(HF_BUILD_APP "Build the command line hairflow (and the GUI hairflow-gui when the widgets are on)" ON)
option(HF_BUILD_TESTS "Build the test suites" ${PROJECT_IS_TOP_LEVEL})
option(HF_BUILD_BENCHMARKS "Build the Google Benchmark targets" ${PROJECT_IS_TOP_LEVEL})
option(HF_WARNINGS_AS_ERRORS "Treat our own warnings as errors" OFF)
option(HF_ENABLE_ASSERTS "Keep HF_ASSERT active in optimised builds" OFF)

# The two real heads that live beside the repository (never copied into it).
set(HF_SHARED_HEADS_DIR "${PROJECT_SOURCE_DIR}/../shared/data/heads" CACHE PATH
    "Folder holding lps_head.obj and ponytail_head.obj for tests and benchmarks")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL 5.5 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)
if(HF_BUILD_APP)
  find_package(CLI11 2.0 CONFIG REQUIRED)
endif()
if(HF_BUILD_WIDGETS)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Test Concurrent)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor FiltersCore FiltersSources FiltersGeneral
    FiltersFlowPaths FiltersModeling IOImage RenderingCore RenderingOpenGL2
    RenderingAnnotation RenderingFreeType InteractionStyle InteractionWidgets GUISupportQt)
endif()
# The hairflow Python module (python/), built when pybind11 and Python 3's headers are found.
# Debian's pybind11 and numpy belong to Debian's python3, so that interpreter is the default: a
# pyenv or venv python3 earlier on PATH does not see python3-numpy (set Python3_EXECUTABLE to
# build for another).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the hairflow module is built for")
endif()
find_package(Python3 3.9 QUIET COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
# Off by default in sanitizer builds (the asan preset): a module built with -fsanitize does not
# load into a python started without the sanitizer's runtime.
set(hf_python_default OFF)
if(pybind11_FOUND AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(hf_python_default ON)
endif()
option(HF_BUILD_PYTHON "Build the hairflow Python module (pybind11)" ${hf_python_default})
if(HF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(Python3 COMPONENTS Interpreter)  # scripts/fuzz.py's short run (tests/CMakeLists.txt)
endif()
if(HF_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

include(cmake/hf_warnings.cmake)

add_subdirectory(core)
if(HF_BUILD_WIDGETS)
  add_subdirectory(widgets)
endif()
if(HF_BUILD_APP)
  add_subdirectory(app)
endif()
if(HF_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(HF_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(HF_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.21...3.25)
# C is needed by VTK's config (its MPI target probes the C compiler).
project(HairFlow VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Sketch-based vector-field hairstyling (Wang, Sun and Zhang 2009)")

include(CMakeDependentOption)
option(HF_BUILD_WIDGETS "Build the Qt5/VTK widgets layer" ON)
cmake_dependent_option(HF_BUILD_APP "Build the GUI application" ON "HF_BUILD_WIDGETS" OFF)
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
find_package(CLI11 2.0 CONFIG REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)
if(HF_BUILD_WIDGETS)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Test Concurrent)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor FiltersCore FiltersSources FiltersGeneral
    FiltersFlowPaths FiltersModeling IOImage RenderingCore RenderingOpenGL2
    RenderingAnnotation RenderingFreeType InteractionStyle InteractionWidgets GUISupportQt)
endif()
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
add_subdirectory(app)
if(HF_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(HF_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

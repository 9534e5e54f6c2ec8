# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(hf_bench pipeline_bench.cpp regions_bench.cpp trace_bench.cpp ${PROJECT_SOURCE_DIR}/tests/support/builders.cpp)
target_include_directories(hf_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(hf_bench PRIVATE hf::core benchmark::benchmark hf_warnings)
target_compile_features(hf_bench PRIVATE cxx_std_20)
target_compile_definitions(hf_bench PRIVATE
  HF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  HF_SHARED_HEADS_DIR="${HF_SHARED_HEADS_DIR}")

# The Laplace solve against CHOLMOD (libsuitesparse-dev), benchmarked only: core does not use it.
find_path(HF_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(HF_CHOLMOD_LIBRARY cholmod)
if(HF_CHOLMOD_INCLUDE_DIR AND HF_CHOLMOD_LIBRARY)
  message(STATUS "hf_bench: CHOLMOD found (${HF_CHOLMOD_LIBRARY}): benchmark laplaceCholmod")
  target_include_directories(hf_bench SYSTEM PRIVATE ${HF_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(hf_bench PRIVATE ${HF_CHOLMOD_LIBRARY})
  target_compile_definitions(hf_bench PRIVATE HF_HAVE_CHOLMOD)
else()
  message(STATUS "hf_bench: CHOLMOD not found: no laplaceCholmod benchmark")
endif()

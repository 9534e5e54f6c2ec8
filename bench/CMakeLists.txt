# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(hf_bench pipeline_bench.cpp regions_bench.cpp trace_bench.cpp ${PROJECT_SOURCE_DIR}/tests/support/builders.cpp)
target_include_directories(hf_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(hf_bench PRIVATE hf::core benchmark::benchmark hf_warnings)
target_compile_features(hf_bench PRIVATE cxx_std_20)
target_compile_definitions(hf_bench PRIVATE
  HF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  HF_SHARED_HEADS_DIR="${HF_SHARED_HEADS_DIR}")

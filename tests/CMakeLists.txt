# SPDX-License-Identifier: GPL-3.0-or-later
include(GoogleTest)

add_executable(hf_core_tests
  support/builders.cpp
  core/geometry/mesh_test.cpp
  core/geometry/spatial_index_test.cpp
  core/geometry/head_model_test.cpp
  core/geometry/head_samples_test.cpp
  core/geometry/mannequin_test.cpp
  core/io/mesh_io_test.cpp
  core/io/document_io_test.cpp
  core/io/strand_export_test.cpp
  core/constraints/curve_geometry_test.cpp
  core/constraints/constraint_set_test.cpp
  core/field/vector_field_test.cpp
  core/strands/wisp_regions_test.cpp
  core/strands/growth_test.cpp
  core/strands/members_test.cpp
  core/strands/curl_test.cpp
  core/pipeline_test.cpp
)
target_include_directories(hf_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hf_core_tests PRIVATE hf::core GTest::gtest GTest::gtest_main hf_warnings)
target_compile_features(hf_core_tests PRIVATE cxx_std_20)
target_compile_definitions(hf_core_tests PRIVATE
  HF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  HF_SHARED_HEADS_DIR="${HF_SHARED_HEADS_DIR}")
gtest_discover_tests(hf_core_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS core)

if(HF_BUILD_WIDGETS)
  add_subdirectory(widgets)
endif()

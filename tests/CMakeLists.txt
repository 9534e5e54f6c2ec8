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
  core/strands/edits_test.cpp
  core/pipeline_test.cpp
)
# core/src for the geometry module's CGAL error bridge (geometry/cgal_errors.h), tested directly.
target_include_directories(hf_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(hf_core_tests PRIVATE hf::core CGAL::CGAL GTest::gtest GTest::gtest_main hf_warnings)
target_compile_features(hf_core_tests PRIVATE cxx_std_20)
target_compile_definitions(hf_core_tests PRIVATE
  HF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  HF_SHARED_HEADS_DIR="${HF_SHARED_HEADS_DIR}")
gtest_discover_tests(hf_core_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS core)

if(HF_BUILD_WIDGETS)
  add_subdirectory(widgets)
endif()
if(HF_BUILD_APP)
  add_subdirectory(app)
endif()

# The command line, as a user runs it: exit status 0 and files on success, 1 and one line on
# stderr naming the problem otherwise.
set(hf_cli_out ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${hf_cli_out})
add_test(NAME cli.generate_writes_every_format
  COMMAND hairflow generate ${PROJECT_SOURCE_DIR}/data/styles/fig14_five_straight.json
          --wisps 20 --strands 5 --out ${hf_cli_out}/s.vtp ${hf_cli_out}/s.obj ${hf_cli_out}/s.hair
          ${hf_cli_out}/s.usda ${hf_cli_out}/f.vti --report ${hf_cli_out}/r.json)
set_tests_properties(cli.generate_writes_every_format PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "20 wisps, 100 strands.*wrote.*f.vti")
# User errors: status 1 and one line on stderr naming the problem (cli_expect_error.cmake).
function(hf_cli_error name expect)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:hairflow>;${ARGN}" "-DEXPECT=${expect}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_expect_error.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()
hf_cli_error(missing_document_is_a_user_error "no_such.json"
  generate ${hf_cli_out}/no_such.json --out ${hf_cli_out}/x.vtp)
hf_cli_error(bad_view_is_a_user_error "--view: diagonal not in"
  render ${PROJECT_SOURCE_DIR}/data/styles/fig14_five_straight.json --out ${hf_cli_out}/x.png --view diagonal)
hf_cli_error(render_needs_a_png "unknown image format '.jpg'"
  render ${PROJECT_SOURCE_DIR}/data/styles/fig14_five_straight.json --out ${hf_cli_out}/x.jpg)
hf_cli_error(out_of_range_option_is_a_user_error "--wisps"
  generate ${PROJECT_SOURCE_DIR}/data/styles/fig14_five_straight.json --wisps 0)
hf_cli_error(missing_subcommand_is_a_user_error "subcommand")
add_test(NAME cli.unknown_format_names_the_extension
  COMMAND hairflow generate ${PROJECT_SOURCE_DIR}/data/styles/fig14_five_straight.json --out x.xyz)
set_tests_properties(cli.unknown_format_names_the_extension PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "unknown output format '.xyz'")

# === Fuzzer (issue 8 §6)
# A short run of scripts/fuzz.py: mutated documents and broken meshes against the CLI, each
# answered by output without NaN or by one line on stderr (docs/fuzzing.md has the long run).
if(Python3_Interpreter_FOUND)
  add_test(NAME fuzz.short_run
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/fuzz.py --runs 60 --seed 8 --jobs 2
            --cell 0.02 --wisps 20 --strands 5 --timeout 60 --hairflow $<TARGET_FILE:hairflow>
            --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
  set_tests_properties(fuzz.short_run PROPERTIES LABELS fuzz TIMEOUT 1500
    PASS_REGULAR_EXPRESSION "60 passed, 0 failed")
endif()

# SPDX-License-Identifier: GPL-3.0-or-later
include(GoogleTest)

add_executable(hf_core_tests
  support/builders.cpp
  core/expected_test.cpp
  core/geometry/mesh_test.cpp
  core/geometry/spatial_index_test.cpp
  core/geometry/head_model_test.cpp
  core/geometry/head_samples_test.cpp
  core/geometry/mannequin_test.cpp
  core/document/size_budget_test.cpp
  core/document/parameters_test.cpp
  core/document/document_changes_test.cpp
  core/io/mesh_io_test.cpp
  core/io/document_io_test.cpp
  core/io/strand_export_test.cpp
  core/io/strand_import_test.cpp
  core/io/samples_cache_test.cpp
  core/io/atomic_file_test.cpp
  core/io/report_test.cpp
  core/io/fit_report_test.cpp
  core/io/statistics_test.cpp
  core/constraints/curve_geometry_test.cpp
  core/constraints/constraint_set_test.cpp
  core/field/vector_field_test.cpp
  core/field/laplace_field_test.cpp
  core/field/grid_multigrid_test.cpp
  core/field/fill_layers_test.cpp
  core/fit/hairstyle_fit_test.cpp
  core/strands/wisp_regions_test.cpp
  core/strands/growth_test.cpp
  core/strands/growth_trace_test.cpp
  core/strands/members_test.cpp
  core/strands/curl_test.cpp
  core/strands/curl_owner_test.cpp
  core/strands/curl_realised_test.cpp
  core/strands/ponytail_test.cpp
  core/strands/edits_test.cpp
  core/strands/curve_fidelity_test.cpp
  core/pipeline_test.cpp
  core/pipeline_cache_test.cpp
  core/pipeline_stages_test.cpp
)
# core/src for the geometry module's CGAL error bridge (geometry/cgal_errors.h), tested directly.
target_include_directories(hf_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(hf_core_tests PRIVATE hf::core CGAL::CGAL GTest::gtest GTest::gtest_main
  nlohmann_json::nlohmann_json TBB::tbb hf_warnings)
target_compile_features(hf_core_tests PRIVATE cxx_std_20)
target_compile_definitions(hf_core_tests PRIVATE
  HF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  HF_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
  HF_SHARED_HEADS_DIR="${HF_SHARED_HEADS_DIR}")
# Tests named `RealHead...` need the shared real heads (HF_SHARED_HEADS_DIR): labelled `real-heads`,
# they skip with a one-line reason when the folder is missing (scripts/test.sh fails when any of
# them skipped while it is there). Each such property is also tested on the built-in head.
set(hf_real_heads_filter "*.RealHead*")
gtest_discover_tests(hf_core_tests DISCOVERY_MODE PRE_TEST TEST_FILTER "-${hf_real_heads_filter}"
  PROPERTIES LABELS core)
# (gtest_discover_tests marks a GTEST_SKIP as skipped in ctest, and takes one label per list.)
gtest_discover_tests(hf_core_tests DISCOVERY_MODE PRE_TEST TEST_FILTER "${hf_real_heads_filter}"
  PROPERTIES LABELS real-heads)

if(HF_BUILD_WIDGETS)
  add_subdirectory(widgets)
endif()
if(HF_BUILD_APP AND HF_BUILD_WIDGETS)
  add_subdirectory(app)
endif()
# === The command line (everything below needs HF_BUILD_APP)
if(NOT HF_BUILD_APP)
  return()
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
# Over the memory budget: refused in one line before anything is built (it would take 31 GB).
hf_cli_error(over_the_memory_budget_is_a_user_error
  "wisps.count: 20000 wisps x 100 strands x 120 nodes need up to about [0-9.]+ GB, over the 4.0 GB limit"
  generate ${PROJECT_SOURCE_DIR}/data/styles/fig10_straight.json --wisps 20000 --strands 100)
# Issue 9 item 9: a stroke of a few pixels is refused when the document is read, naming it.
hf_cli_error(short_stroke_is_refused_naming_the_curve "^hairflow: .*curves\\[1\\]\\.stroke: 3 px long, draw at least 8 px$"
  generate ${CMAKE_CURRENT_SOURCE_DIR}/cli/short_stroke.json --out ${hf_cli_out}/short.vtp)
add_test(NAME cli.unknown_format_names_the_extension
  COMMAND hairflow generate ${PROJECT_SOURCE_DIR}/data/styles/fig14_five_straight.json --out x.xyz)
set_tests_properties(cli.unknown_format_names_the_extension PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "unknown output format '.xyz'")

# === Outputs and exports (issue 8 §4, §7)
# One-line messages: the unknown command is named, the document path printed once, control
# characters in names escaped, --seed in the document's range, head and --report by extension.
set(hf_fig14 ${PROJECT_SOURCE_DIR}/data/styles/fig14_five_straight.json)
hf_cli_error(unknown_command_is_named
  "^hairflow: unknown command 'sculpt' \\(expected generate, render, head, fit, layers or trace; see hairflow --help\\)$"
  sculpt ${hf_fig14})
hf_cli_error(document_path_is_named_once "^hairflow: no_such_dir/x\\.json: cannot open \\(no such file\\)$"
  generate no_such_dir/x.json)
hf_cli_error(control_characters_in_names_are_escaped "^hairflow: bad\\\\nname\\.json: cannot open"
  generate "bad\nname.json")
hf_cli_error(tabs_and_carriage_returns_are_escaped
  "^hairflow: a\\\\tb\\\\rc\\.xyz: unknown output format '\\.xyz'"
  generate ${hf_fig14} --out "a\tb\rc.xyz")
hf_cli_error(negative_seed_is_refused
  "^hairflow: --seed: expected an integer from 0 to 18446744073709551615, got '-1'"
  generate ${hf_fig14} --seed -1)
hf_cli_error(head_writes_obj_only "^hairflow: h\\.ply: unknown mesh format '\\.ply' \\(expected \\.obj\\)$"
  head --out h.ply)
hf_cli_error(report_must_be_json
  "^hairflow: /dev/null: the report is JSON: give a \\.json file name, or - for standard output$"
  generate ${hf_fig14} --report /dev/null)
hf_cli_error(out_folder_is_checked_before_the_document
  "^hairflow: no_such_dir/x\\.vtp: folder no_such_dir does not exist$"
  generate no_such_dir/doc.json --out no_such_dir/x.vtp)

find_program(HF_PYTHON3 NAMES python3)
# The export checks read the files with usd-core and VTK: a venv made with
#   /usr/bin/python3 -m venv --system-site-packages build/venv-usd && build/venv-usd/bin/pip install usd-core
# has both (VTK from Debian's python3-vtk9); without them those checks are skipped.
set(HF_EXPORTS_PYTHON "" CACHE FILEPATH
  "Python for the export checks (usd-core, python3-vtk9); default build/venv-usd, /usr/bin/python3, python3")
# Debian's python3-vtk9 is importable only by Debian's own interpreter, so that comes next.
find_program(HF_DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(hf_exports_python ${HF_EXPORTS_PYTHON})
if(NOT hf_exports_python AND EXISTS ${PROJECT_SOURCE_DIR}/build/venv-usd/bin/python3)
  set(hf_exports_python ${PROJECT_SOURCE_DIR}/build/venv-usd/bin/python3)
elseif(NOT hf_exports_python AND HF_DEBIAN_PYTHON3)
  set(hf_exports_python ${HF_DEBIAN_PYTHON3})
elseif(NOT hf_exports_python)
  set(hf_exports_python ${HF_PYTHON3})
endif()
if(hf_exports_python)
  # fig13_cut.json cuts 8 strands to their root: every format must carry the same counts.
  set(hf_exports_out ${CMAKE_CURRENT_BINARY_DIR}/exports)
  file(MAKE_DIRECTORY ${hf_exports_out})
  add_test(NAME exports.generate_fig13_cut
    COMMAND hairflow generate ${PROJECT_SOURCE_DIR}/data/styles/fig13_cut.json
            --out ${hf_exports_out}/e.vtp ${hf_exports_out}/e.obj ${hf_exports_out}/e.hair
            ${hf_exports_out}/e.usda ${hf_exports_out}/e.vti --report ${hf_exports_out}/e.json)
  add_test(NAME exports.generate_fig13_cut_obj_segments
    COMMAND hairflow generate ${PROJECT_SOURCE_DIR}/data/styles/fig13_cut.json --obj-segments
            --out ${hf_exports_out}/e_segments.obj)
  set_tests_properties(exports.generate_fig13_cut exports.generate_fig13_cut_obj_segments
    PROPERTIES LABELS exports FIXTURES_SETUP hf_exports)
  foreach(mode obj usda vtk)
    add_test(NAME exports.read_back_${mode}
      COMMAND ${hf_exports_python} ${CMAKE_CURRENT_SOURCE_DIR}/exports/check_exports.py ${mode}
              ${hf_exports_out})
    set_tests_properties(exports.read_back_${mode} PROPERTIES LABELS exports
      FIXTURES_REQUIRED hf_exports SKIP_RETURN_CODE 77)
  endforeach()
endif()
if(HF_PYTHON3)
  # Symlinks, FIFOs, read-only files, --report, checks before work, all-or-nothing outputs and
  # SIGTERM mid-write (tests/cli/outputs_check.py).
  foreach(case refused_targets report before_work all_or_nothing kill)
    add_test(NAME cli.outputs.${case}
      COMMAND ${HF_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/outputs_check.py $<TARGET_FILE:hairflow>
              ${PROJECT_SOURCE_DIR}/data/styles ${CMAKE_CURRENT_BINARY_DIR}/cli_outputs ${case})
    set_tests_properties(cli.outputs.${case} PROPERTIES LABELS cli)
  endforeach()
  # --field-method: the report gives the Laplace solve, and the .vti is the other field.
  add_test(NAME cli.field_method_laplace_writes_the_other_field
    COMMAND ${HF_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/field_method_check.py $<TARGET_FILE:hairflow>
            ${hf_fig14} ${CMAKE_CURRENT_BINARY_DIR}/cli_field_method)
  set_tests_properties(cli.field_method_laplace_writes_the_other_field PROPERTIES LABELS cli)
endif()
hf_cli_error(bad_field_method_is_a_user_error "--field-method: poisson not in"
  generate ${hf_fig14} --field-method poisson)

# === hairflow fit and hairflow layers (issue 11 §4, §1): round trips on our own .hair and .vtp,
# hand-written strands in centimetres, the layer table against the report, the field after layer 0.
if(HF_PYTHON3)
  foreach(case round_trip_hair round_trip_vtp hand_written base layers)
    add_test(NAME cli.fit.${case}
      COMMAND ${HF_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/fit_check.py $<TARGET_FILE:hairflow>
              ${PROJECT_SOURCE_DIR}/data/styles ${CMAKE_CURRENT_BINARY_DIR}/cli_fit ${case})
    set_tests_properties(cli.fit.${case} PROPERTIES LABELS cli)
  endforeach()
endif()
set(hf_fit_in ${CMAKE_CURRENT_SOURCE_DIR}/cli/fit)
hf_cli_error(fit_missing_strands_file "^hairflow: no_such\\.hair: cannot open \\(no such file\\)$"
  fit no_such.hair --out ${hf_cli_out}/fit.json)
hf_cli_error(fit_unreadable_strands_name_the_line "^hairflow: .*bad_vertex\\.obj:4: bad vertex coordinate 'x'$"
  fit ${hf_fit_in}/bad_vertex.obj --out ${hf_cli_out}/fit.json)
hf_cli_error(fit_zero_strands "^hairflow: .*one_point\\.obj: holds no strand of two points or more \\(1 shorter ones skipped\\)$"
  fit ${hf_fit_in}/one_point.obj --out ${hf_cli_out}/fit.json)
hf_cli_error(fit_strands_far_from_the_head
  "^hairflow: fit: no strand root lies within 2\\.0 cm of the scalp \\(nearest [0-9.]+ cm\\): check the head and --scale$"
  fit ${hf_fit_in}/far.obj --out ${hf_cli_out}/fit.json)
hf_cli_error(fit_centimetres_read_as_metres_are_far_from_the_head
  "^hairflow: fit: no strand root lies within 2\\.0 cm of the scalp"
  fit ${hf_fit_in}/two.obj --scale 100 --out ${hf_cli_out}/fit.json)
hf_cli_error(fit_guides_below_one "^hairflow: --guides: Value 0 not in range 1 to 100000"
  fit ${hf_fit_in}/two.obj --guides 0 --out ${hf_cli_out}/fit.json)
hf_cli_error(fit_more_guides_than_strands "^hairflow: fit: --guides 3 exceeds the 2 strands that can be guides$"
  fit ${hf_fit_in}/two.obj --guides 3 --out ${hf_cli_out}/fit.json)
hf_cli_error(fit_absurd_scale
  "^hairflow: --scale 1e\\+09: expected a factor from 1e-06 to 1e\\+06 \\(0\\.01 for centimetres, 0\\.001 for millimetres\\)$"
  fit ${hf_fit_in}/two.obj --scale 1e9 --out ${hf_cli_out}/fit.json)
hf_cli_error(fit_zero_scale "^hairflow: --scale 0: expected a factor"
  fit ${hf_fit_in}/two.obj --scale 0 --out ${hf_cli_out}/fit.json)
hf_cli_error(fit_missing_head
  "^hairflow: no_head\\.obj: cannot open \\(no such file\\) \\(--head; omit it for the built-in mannequin head\\)$"
  fit ${hf_fit_in}/two.obj --head no_head.obj --out ${hf_cli_out}/fit.json)
hf_cli_error(fit_writes_a_json_document "^hairflow: fit\\.vtp: the fitted hairstyle is a document: give a \\.json file name$"
  fit ${hf_fit_in}/two.obj --out fit.vtp)
hf_cli_error(fit_field_file_is_not_strands "^hairflow: field\\.vti: \\.vti holds a vector field, not strands"
  fit field.vti --out ${hf_cli_out}/fit.json)
hf_cli_error(fit_report_is_not_the_document "^hairflow: same\\.json: given as both --out and --report$"
  fit ${hf_fit_in}/two.obj --out same.json --report same.json)
hf_cli_error(fit_never_replaces_the_base "^hairflow: .*two_base\\.json: is the --base document itself \\(not replaced by the fit\\)$"
  fit ${hf_fit_in}/two.obj --base ${hf_fit_in}/two_base.json --out ${hf_fit_in}/two_base.json)
hf_cli_error(layers_unknown_output "^hairflow: l\\.txt: unknown output format '\\.txt' \\(expected \\.json or \\.csv for the layers, \\.vti for the field\\)$"
  layers ${hf_fig14} --out l.txt)
hf_cli_error(layers_after_needs_a_vti "^hairflow: --after: writes the field after a layer: give a \\.vti file to --out$"
  layers ${hf_fig14} --after 2 --out ${hf_cli_out}/l.csv)
hf_cli_error(layers_after_past_the_last_layer "^hairflow: --after 100000: the fill has layers 0 to [0-9]+$"
  layers ${hf_fig14} --after 100000 --out ${hf_cli_out}/l.vti)

# === hairflow trace (issue 11 §2): the file's promises, the steps against the .vtp and .obj
# masters of the same document, one-line errors (tests/cli/trace_check.py).
if(HF_PYTHON3)
  foreach(case steps exports errors)
    add_test(NAME cli.trace.${case}
      COMMAND ${HF_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/trace_check.py $<TARGET_FILE:hairflow>
              ${PROJECT_SOURCE_DIR}/data/styles ${CMAKE_CURRENT_BINARY_DIR}/cli_trace ${case})
    set_tests_properties(cli.trace.${case} PROPERTIES LABELS cli)
  endforeach()
endif()

# === Many hairstyles (README): the GNU parallel recipe on three documents.
find_program(HF_GNU_PARALLEL parallel)
if(HF_GNU_PARALLEL)
  add_test(NAME cli.generate_many_with_gnu_parallel
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generate_many_test.sh $<TARGET_FILE:hairflow> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.generate_many_with_gnu_parallel PROPERTIES LABELS cli)
endif()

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

# SPDX-License-Identifier: GPL-3.0-or-later
# The application's tests: QtTest classes, one binary. The window's parts (document session,
# intents, result presentation, layers binding, icons, About box) have their own classes; the
# end-to-end class drives the real main window (sketching with mouse events, panels, undo,
# files). Those that need an X display (ctest runs under xvfb-run) skip without one.
set(hf_app_test_sources
  main_window_test.cpp
  pipeline_runner_test.cpp
  document_session_test.cpp
  edit_intents_test.cpp
  result_presenter_test.cpp
  layers_binding_test.cpp
  field_panel_test.cpp
  tool_icons_test.cpp
  about_dialog_test.cpp
  reference_fit_test.cpp
  trace_stepper_test.cpp)
add_executable(hf_app_tests app_test_main.cpp app_test.h window_fixture.h ${hf_app_test_sources})
target_include_directories(hf_app_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(hf_app_tests PRIVATE hf_app_lib Qt5::Test hf_warnings)
target_compile_features(hf_app_tests PRIVATE cxx_std_20)
target_compile_definitions(hf_app_tests PRIVATE HF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
set_target_properties(hf_app_tests PROPERTIES AUTOMOC ON)
vtk_module_autoinit(TARGETS hf_app_tests MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::GUISupportQt)

# One CTest test per test function (app.<Class>.<function>), read from each class's
# `private slots:` block, so a function that skips shows as skipped rather than passed.
function(hf_add_app_test_functions target)
  foreach(source IN LISTS ARGN)
    set(path ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
    file(STRINGS ${path} lines)
    set(class "")
    set(in_slots FALSE)
    foreach(line IN LISTS lines)
      if(line MATCHES "^class ([A-Za-z0-9_]+) : public QObject")
        set(class ${CMAKE_MATCH_1})
      elseif(line MATCHES "^ private slots:")
        set(in_slots TRUE)
      elseif(in_slots AND (line MATCHES "^ (private|public|protected)" OR line MATCHES "^}"))
        set(in_slots FALSE)
      elseif(in_slots AND line MATCHES "^  void ([A-Za-z0-9_]+)\\(\\)")
        set(function ${CMAKE_MATCH_1})
        if(NOT function MATCHES "^(initTestCase|init|cleanup|cleanupTestCase)$")
          add_test(NAME app.${class}.${function} COMMAND ${target} ${class} ${function})
          # One at a time, as when they were one process: windows share the display's focus.
          set_tests_properties(app.${class}.${function} PROPERTIES
            LABELS gui TIMEOUT 600 SKIP_REGULAR_EXPRESSION "SKIP   : "
            RESOURCE_LOCK hf_app_display)
        endif()
      endif()
    endforeach()
  endforeach()
endfunction()
hf_add_app_test_functions(hf_app_tests ${hf_app_test_sources})

# Not a test: the measurement behind the README's GUI figures (run it under X or xvfb-run).
add_executable(hf_gui_measure gui_measure.cpp)
target_include_directories(hf_gui_measure PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(hf_gui_measure PRIVATE hf_app_lib Qt5::Test VTK::RenderingCore hf_warnings)
target_compile_features(hf_gui_measure PRIVATE cxx_std_20)
target_compile_definitions(hf_gui_measure PRIVATE HF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
vtk_module_autoinit(TARGETS hf_gui_measure MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::GUISupportQt)

# Not a test: screenshots of the fill layers and the A/B view (hf_field_shots OUTDIR docs...).
add_executable(hf_field_shots field_shots.cpp)
target_link_libraries(hf_field_shots PRIVATE hf_app_lib Qt5::Test hf_warnings)
target_compile_features(hf_field_shots PRIVATE cxx_std_20)
vtk_module_autoinit(TARGETS hf_field_shots MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::GUISupportQt)
# Under the asan preset a freed command is quarantined, so the next one never gets its address and
# the dangling-pointer comparison this test guards against (issue 10) would pass unseen: without
# quarantine the allocator reuses the address, as glibc's does.
set_tests_properties(app.EditIntentsTest.deletedEditCommandIsNotTouched PROPERTIES
  ENVIRONMENT "ASAN_OPTIONS=quarantine_size_mb=0:thread_local_quarantine_size_kb=0")

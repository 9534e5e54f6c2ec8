# SPDX-License-Identifier: GPL-3.0-or-later
# The application's end-to-end tests: QtTest drives the real main window (sketching with mouse
# events, panels, undo, files) under an X display; without one every test skips.
add_executable(hf_app_tests main_window_test.cpp)
target_include_directories(hf_app_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(hf_app_tests PRIVATE hf_app_lib Qt5::Test hf_warnings)
target_compile_features(hf_app_tests PRIVATE cxx_std_20)
target_compile_definitions(hf_app_tests PRIVATE HF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
set_target_properties(hf_app_tests PROPERTIES AUTOMOC ON)
vtk_module_autoinit(TARGETS hf_app_tests MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::GUISupportQt)
add_test(NAME hf_app_tests COMMAND hf_app_tests)
set_tests_properties(hf_app_tests PROPERTIES LABELS gui TIMEOUT 600)

# Not a test: the measurement behind the README's GUI figures (run it under X or xvfb-run).
add_executable(hf_gui_measure gui_measure.cpp)
target_include_directories(hf_gui_measure PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(hf_gui_measure PRIVATE hf_app_lib Qt5::Test VTK::RenderingCore hf_warnings)
target_compile_features(hf_gui_measure PRIVATE cxx_std_20)
target_compile_definitions(hf_gui_measure PRIVATE HF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
vtk_module_autoinit(TARGETS hf_gui_measure MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::GUISupportQt)

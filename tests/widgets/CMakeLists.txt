# SPDX-License-Identifier: GPL-3.0-or-later
# Widgets tests: adapters (no OpenGL) and an offscreen render (needs an X display or Xvfb).
add_executable(hf_widgets_tests
  ../support/builders.cpp
  vtk_convert_test.cpp
  hair_scene_test.cpp
  offscreen_render_test.cpp
  field_layers_test.cpp
  hair_viewport_test.cpp
  edits_panel_test.cpp
  wisps_panel_test.cpp
  parameters_panel_test.cpp
  statistics_panel_test.cpp
  fill_layer_view_test.cpp
  tiny_result.h
)
target_include_directories(hf_widgets_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set(hf_widgets_tests_vtk
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::FiltersCore
  VTK::RenderingAnnotation
  VTK::IOImage
  VTK::RenderingCore
  VTK::RenderingOpenGL2
)
target_link_libraries(hf_widgets_tests PRIVATE
  hf::widgets ${hf_widgets_tests_vtk} Qt5::Test GTest::gtest GTest::gtest_main hf_warnings)
target_compile_features(hf_widgets_tests PRIVATE cxx_std_20)
target_compile_definitions(hf_widgets_tests PRIVATE
  HF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  HF_SHARED_HEADS_DIR="${HF_SHARED_HEADS_DIR}")
vtk_module_autoinit(TARGETS hf_widgets_tests MODULES VTK::GUISupportQt ${hf_widgets_tests_vtk})
gtest_discover_tests(hf_widgets_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS widgets)

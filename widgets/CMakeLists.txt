# SPDX-License-Identifier: GPL-3.0-or-later
# The VTK/Qt layer: core results -> VTK data and scenes, offscreen rendering.
add_library(hf_widgets STATIC
  src/vtk_convert.cpp
  src/hair_scene.cpp
  src/virtual_display.cpp
  src/offscreen_render.cpp
  src/hair_viewport.cpp
  src/field_layers.cpp
  src/layers_panel.cpp
  src/layer_player.cpp
  src/layer_plot.cpp
  src/angle_map.cpp
  src/layers_binding.cpp
  src/curves_panel.cpp
  src/parameters_panel.cpp
  src/statistics_panel.cpp
  src/edits_panel.cpp
  src/wisps_panel.cpp
  src/trace_view.cpp
  src/trace_inspector.cpp
  src/value_text.h
  include/hf/widgets/hair_viewport.h
  include/hf/widgets/layers_panel.h
  include/hf/widgets/layer_player.h
  include/hf/widgets/layer_plot.h
  include/hf/widgets/angle_map.h
  include/hf/widgets/layers_binding.h
  include/hf/widgets/curves_panel.h
  include/hf/widgets/parameters_panel.h
  include/hf/widgets/statistics_panel.h
  include/hf/widgets/edits_panel.h
  include/hf/widgets/wisps_panel.h
  include/hf/widgets/trace_view.h
  include/hf/widgets/trace_inspector.h
)
add_library(hf::widgets ALIAS hf_widgets)
target_include_directories(hf_widgets PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(hf_widgets PUBLIC cxx_std_20)
set_target_properties(hf_widgets PROPERTIES AUTOMOC ON)

set(hf_widgets_vtk_private
  VTK::CommonCore
  VTK::CommonColor
  VTK::CommonDataModel
  VTK::FiltersCore
  VTK::FiltersGeneral
  VTK::FiltersModeling
  VTK::FiltersSources
  VTK::FiltersFlowPaths
  VTK::IOImage
  VTK::InteractionStyle
  VTK::InteractionWidgets
  VTK::RenderingAnnotation
  VTK::RenderingCore
  VTK::RenderingFreeType
  VTK::RenderingOpenGL2
)
target_link_libraries(hf_widgets
  PUBLIC hf::core Qt5::Widgets VTK::GUISupportQt
  PRIVATE ${hf_widgets_vtk_private} ${CMAKE_DL_LIBS} hf_warnings)
vtk_module_autoinit(TARGETS hf_widgets MODULES VTK::GUISupportQt ${hf_widgets_vtk_private})

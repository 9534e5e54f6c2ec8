# SPDX-License-Identifier: GPL-3.0-or-later
# The headless command line; it renders through the widgets layer when that is built.
add_library(hf_cli STATIC cli_commands.cpp cli_fit.cpp cli_layers.cpp cli_trace.cpp)
target_include_directories(hf_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hf_cli PUBLIC hf::core PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json hf_warnings)
target_compile_features(hf_cli PUBLIC cxx_std_20)

add_executable(hairflow cli_main.cpp)
target_link_libraries(hairflow PRIVATE hf_cli hf_warnings)
if(HF_BUILD_WIDGETS)
  target_link_libraries(hairflow PRIVATE hf::widgets)
  target_compile_definitions(hairflow PRIVATE HF_HAVE_WIDGETS)
  vtk_module_autoinit(TARGETS hairflow MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::GUISupportQt)
endif()

# The GUI: a library of the window and its parts (so QtTest can drive each, and the real
# window), and a thin executable. The window only assembles and wires: the document and its
# files are the session's, strokes and edits become commands in the intents, results reach the
# panels through the presenter.
if(HF_BUILD_WIDGETS)
  add_library(hf_app_lib STATIC
    main_window.cpp main_window.h
    window_actions.cpp window_actions.h
    document_session.cpp document_session.h
    edit_intents.cpp edit_intents.h
    result_presenter.cpp result_presenter.h
    file_menu.cpp file_menu.h
    file_dialogs.cpp file_dialogs.h
    run_status.cpp run_status.h
    undo_keys.cpp undo_keys.h
    tool_icons.cpp tool_icons.h
    about_dialog.cpp about_dialog.h
    commands.cpp commands.h
    pipeline_runner.cpp pipeline_runner.h
    reference_fit.cpp reference_fit.h
    reference_menu.cpp reference_menu.h
    fit_dialog.cpp fit_dialog.h
    trace_stepper.cpp trace_stepper.h
    trace_menu.cpp trace_menu.h
    teaching_tools.cpp teaching_tools.h
    field_comparison.cpp field_comparison.h)
  target_include_directories(hf_app_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(hf_app_lib PUBLIC hf::widgets hf::core hf_cli Qt5::Widgets Qt5::Concurrent PRIVATE hf_warnings)
  target_compile_features(hf_app_lib PUBLIC cxx_std_20)
  set_target_properties(hf_app_lib PROPERTIES AUTOMOC ON AUTOUIC ON AUTORCC ON)
  # The example hairstyle the window starts on, and the version the About box shows.
  target_compile_definitions(hf_app_lib PRIVATE
    HF_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    HF_VERSION="${PROJECT_VERSION}")

  add_executable(hairflow-gui main.cpp)
  target_link_libraries(hairflow-gui PRIVATE hf_app_lib hf_warnings)
  vtk_module_autoinit(TARGETS hairflow-gui hf_app_lib MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::GUISupportQt)
endif()

install(TARGETS hairflow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

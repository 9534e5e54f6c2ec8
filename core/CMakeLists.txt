# SPDX-License-Identifier: GPL-3.0-or-later
include(GNUInstallDirs)
add_library(hf_core STATIC
  src/geometry/mesh.cpp
  src/geometry/grid.cpp
  src/geometry/spatial_index.cpp
  src/geometry/polygon_soup.cpp
  src/geometry/head_model.cpp
  src/geometry/head_samples.cpp
  src/geometry/mannequin.cpp
  src/document/hairstyle_document.cpp
  src/document/size_budget.cpp
  src/document/parameters.cpp
  src/document/document_changes.cpp
  src/constraints/curve_geometry.cpp
  src/constraints/constraint_set.cpp
  src/constraints/curves.cpp
  src/field/field_fill.cpp
  src/field/field_sampling.cpp
  src/field/field_grid.cpp
  src/field/laplace_field.cpp
  src/field/field_method.cpp
  src/field/grid_multigrid.cpp
  src/field/fill_layers.cpp
  src/strands/strand_set.cpp
  src/strands/wisp_regions.cpp
  src/strands/growth.cpp
  src/strands/growth_trace.cpp
  src/strands/masters.cpp
  src/strands/curled_masters.cpp
  src/strands/wisp_members.cpp
  src/strands/members.cpp
  src/strands/curl.cpp
  src/strands/curl_owner.cpp
  src/strands/ponytail.cpp
  src/strands/edits.cpp
  src/strands/edited_hair.cpp
  src/strands/curve_fidelity.cpp
  src/io/mesh_io.cpp
  src/io/document_io.cpp
  src/io/atomic_file.cpp
  src/io/strand_export.cpp
  src/io/strand_import.cpp
  src/io/head_io.cpp
  src/io/samples_cache.cpp
  src/fit/strand_distance.cpp
  src/fit/hairstyle_fit.cpp
  src/io/report.cpp
  src/io/fit_report.cpp
  src/io/statistics.cpp
  src/pipeline.cpp
  src/pipeline_trace.cpp
)
add_library(hf::core ALIAS hf_core)
target_include_directories(hf_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(hf_core PUBLIC cxx_std_20)
# nlohmann_json is header-only and our warnings are our own: neither reaches an installed consumer.
target_link_libraries(hf_core
  PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> TBB::tbb Threads::Threads
          $<BUILD_INTERFACE:hf_warnings>)
set_target_properties(hf_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(HF_ENABLE_ASSERTS)
  target_compile_definitions(hf_core PUBLIC HF_ENABLE_ASSERTS)
endif()

# === Installed package: `find_package(HairFlow CONFIG)` gives HairFlow::core.
include(CMakePackageConfigHelpers)
set_target_properties(hf_core PROPERTIES EXPORT_NAME core)
install(TARGETS hf_core EXPORT HairFlowTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/hf DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(hf_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/HairFlow)
install(EXPORT HairFlowTargets NAMESPACE HairFlow:: DESTINATION ${hf_package_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/HairFlowConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/HairFlowConfig.cmake INSTALL_DESTINATION ${hf_package_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/HairFlowConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/HairFlowConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/HairFlowConfigVersion.cmake
        DESTINATION ${hf_package_dir})

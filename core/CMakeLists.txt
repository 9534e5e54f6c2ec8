# SPDX-License-Identifier: GPL-3.0-or-later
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
  src/constraints/curve_geometry.cpp
  src/constraints/constraint_set.cpp
  src/field/vector_field.cpp
  src/strands/strand_set.cpp
  src/strands/wisp_regions.cpp
  src/strands/growth.cpp
  src/strands/members.cpp
  src/strands/curl.cpp
  src/strands/edits.cpp
  src/io/mesh_io.cpp
  src/io/document_io.cpp
  src/io/strand_export.cpp
  src/io/head_io.cpp
  src/pipeline.cpp
)
add_library(hf::core ALIAS hf_core)
target_include_directories(hf_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(hf_core PUBLIC cxx_std_20)
target_link_libraries(hf_core
  PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json TBB::tbb Threads::Threads hf_warnings)
set_target_properties(hf_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(HF_ENABLE_ASSERTS)
  target_compile_definitions(hf_core PUBLIC HF_ENABLE_ASSERTS)
endif()

# The point-cloud readers, on their own list: the fuzzers (tests/fuzz) compile them alone.
set(FEATURELINES_READER_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/readers/input.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/readers/ply.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/readers/off.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/readers/obj.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/readers/text.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/readers/las.cpp
  CACHE INTERNAL "")

# The library: one source per stage of Algorithm 1, plus I/O and the composed pipeline.
add_library(featurelines
  ${FEATURELINES_READER_SOURCES}
  src/large_buffers.cpp
  src/knn.cpp
  src/one_ring.cpp
  src/normals.cpp
  src/region_growing.cpp
  src/segmentation.cpp
  src/outliers.cpp
  src/data_borders.cpp
  src/empty_space.cpp
  src/peel_boundaries.cpp
  src/segment_graph.cpp
  src/feature_graph.cpp
  src/pruned_mst.cpp
  src/prune_branches.cpp
  src/grow_connect.cpp
  src/close_gaps.cpp
  src/clean_up.cpp
  src/crease_test.cpp
  src/refine_vertices.cpp
  src/parameters.cpp
  src/pipeline.cpp
  src/report.cpp
  src/polylines.cpp
  src/face_loops.cpp
  src/io.cpp
  src/write_lines.cpp
  src/output_files.cpp
  src/report_json.cpp
  src/openmesh_instances.cpp
)
add_library(featurelines::featurelines ALIAS featurelines)
# featurelines/version.h, from the project's VERSION (the one place the version is written).
configure_file(version.h.in "${CMAKE_CURRENT_BINARY_DIR}/include/featurelines/version.h" @ONLY)
include(GNUInstallDirs)
target_include_directories(featurelines PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(featurelines PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(featurelines
  PUBLIC OpenMeshCore
  PRIVATE Eigen3::Eigen nanoflann::nanoflann OpenMP::OpenMP_CXX)
target_compile_options(featurelines PRIVATE -Wall -Wextra)
# OpenMesh, Eigen and nanoflann are system headers (/usr/include, -isystem), yet GCC 12
# reports -Wmaybe-uninitialized inside OpenMesh's PropertyT<Vec2f>::push_back wherever it
# is instantiated: types.h declares it extern, and this one file instantiates it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/openmesh_instances.cpp
    PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()

# Support for tests and benchmarks: shapes, surface sampling, scoring. Not the algorithm.
add_library(featurelines_tools
  src/tools/sampling.cpp
  src/tools/shapes.cpp
  src/tools/evaluation.cpp
  src/tools/paper_tables.cpp
)
target_link_libraries(featurelines_tools PUBLIC featurelines PRIVATE Eigen3::Eigen nanoflann::nanoflann)
target_compile_options(featurelines_tools PRIVATE -Wall -Wextra)

# The installed package: the library, its public headers (not the tools), and a CMake
# package so that find_package(featurelines 0.1 REQUIRED) gives featurelines::featurelines.
include(CMakePackageConfigHelpers)
set(FEATURELINES_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/featurelines")
install(TARGETS featurelines EXPORT featurelinesTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(DIRECTORY include/featurelines DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT development
        PATTERN tools EXCLUDE)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/include/featurelines/version.h"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/featurelines COMPONENT development)
install(EXPORT featurelinesTargets NAMESPACE featurelines::
        DESTINATION ${FEATURELINES_CMAKE_DIR} COMPONENT development)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/featurelinesConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/featurelinesConfig.cmake"
  INSTALL_DESTINATION ${FEATURELINES_CMAKE_DIR})
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/featurelinesConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/featurelinesConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/featurelinesConfigVersion.cmake"
        DESTINATION ${FEATURELINES_CMAKE_DIR} COMPONENT development)

# The point-cloud readers, on their own list: the fuzzers (tests/fuzz) compile them alone.
set(FEATURELINES_READER_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/readers/input.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/readers/ply.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/readers/off.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/readers/obj.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/readers/text.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/readers/las.cpp
  CACHE INTERNAL "")

# The library: one source per stage of Algorithm 1, plus I/O and the composed pipeline.
add_library(featurelines
  ${FEATURELINES_READER_SOURCES}
  src/internal/large_buffers.cpp
  src/internal/parallel.cpp
  src/internal/morton.cpp
  src/internal/knn_grid.cpp
  src/internal/knn_tree.cpp
  src/internal/openmesh_instances.cpp
  src/segmentation/knn.cpp
  src/segmentation/one_ring.cpp
  src/segmentation/normals.cpp
  src/segmentation/region_growing.cpp
  src/segmentation/segmentation.cpp
  src/segmentation/outliers.cpp
  src/segmentation/scan_lines.cpp
  src/segmentation/peel_boundaries.cpp
  src/graph/segment_graph.cpp
  src/graph/feature_graph.cpp
  src/graph/pruned_mst.cpp
  src/graph/prune_branches.cpp
  src/graph/grow_connect.cpp
  src/graph/clean_up.cpp
  src/polish/close_gaps.cpp
  src/polish/data_borders.cpp
  src/polish/empty_space.cpp
  src/polish/crease_test.cpp
  src/polish/refine_vertices.cpp
  src/polish/polish.cpp
  src/parameters.cpp
  src/pipeline.cpp
  src/io/report.cpp
  src/io/polylines.cpp
  src/io/face_loops.cpp
  src/io/io.cpp
  src/io/write_lines.cpp
  src/io/output_files.cpp
  src/io/report_json.cpp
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
target_compile_options(featurelines PRIVATE ${FEATURELINES_WARNINGS})
# OpenMesh, Eigen and nanoflann are system headers (/usr/include, -isystem), yet GCC 12
# reports -Wmaybe-uninitialized inside OpenMesh's PropertyT<Vec2f>::push_back wherever it
# is instantiated: types.h declares it extern, and this one file instantiates it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/internal/openmesh_instances.cpp
    PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()

# The installed package: the library, its public headers, and a CMake
# package so that find_package(featurelines 0.1 REQUIRED) gives featurelines::featurelines.
include(CMakePackageConfigHelpers)
set(FEATURELINES_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/featurelines")
install(TARGETS featurelines EXPORT featurelinesTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(DIRECTORY include/featurelines DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT development)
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

# The library: one source per stage of Algorithm 1, plus I/O and the composed pipeline.
add_library(featurelines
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
  src/refine_vertices.cpp
  src/pipeline.cpp
  src/report.cpp
  src/polylines.cpp
  src/io.cpp
)
add_library(featurelines::featurelines ALIAS featurelines)
target_include_directories(featurelines PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(featurelines
  PUBLIC OpenMeshCore
  PRIVATE Eigen3::Eigen nanoflann::nanoflann OpenMP::OpenMP_CXX)
target_compile_options(featurelines PRIVATE -Wall -Wextra)

# Support for tests and benchmarks: shapes, surface sampling, scoring. Not the algorithm.
add_library(featurelines_tools
  src/tools/sampling.cpp
  src/tools/shapes.cpp
  src/tools/evaluation.cpp
)
target_link_libraries(featurelines_tools PUBLIC featurelines PRIVATE Eigen3::Eigen nanoflann::nanoflann)
target_compile_options(featurelines_tools PRIVATE -Wall -Wextra)

include(GNUInstallDirs)
install(TARGETS featurelines EXPORT featurelinesTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/featurelines DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        PATTERN tools EXCLUDE)
install(EXPORT featurelinesTargets NAMESPACE featurelines::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/featurelines)

# The quality benchmark (issue 4). Built only on request: the targets are EXCLUDE_FROM_ALL,
# so the normal build (and the CI's tests) never compiles CGAL; bench/run_quality.sh builds
# them explicitly.
find_package(CGAL QUIET)

set(featurelines_quality_sources quality.cpp cases.cpp degrade.cpp scoring.cpp pca_peer.cpp)
if(CGAL_FOUND)
  list(APPEND featurelines_quality_sources vcm_peer.cpp)  # the one CGAL translation unit
else()
  message(STATUS "featurelines bench: CGAL not found (install libcgal-dev): the quality "
                 "benchmark is built without the VCM peer")
  list(APPEND featurelines_quality_sources vcm_none.cpp)
endif()

add_executable(featurelines_quality EXCLUDE_FROM_ALL ${featurelines_quality_sources})
target_link_libraries(featurelines_quality PRIVATE
  featurelines featurelines_tools Eigen3::Eigen nanoflann::nanoflann)
target_compile_definitions(featurelines_quality PRIVATE
  FEATURELINES_DATA_DIR="${FEATURELINES_DATA_DIR}")
target_compile_options(featurelines_quality PRIVATE ${FEATURELINES_WARNINGS})
if(CGAL_FOUND)
  target_link_libraries(featurelines_quality PRIVATE CGAL::CGAL)
  # CGAL's diagonalisation through Eigen, and no CGAL warnings in our build log.
  set_source_files_properties(vcm_peer.cpp PROPERTIES
    COMPILE_DEFINITIONS CGAL_EIGEN3_ENABLED
    COMPILE_OPTIONS "-Wno-unused-parameter;-Wno-deprecated-declarations")
endif()

# ---------------------------------------------------------------------------------------
# The speed and scale benchmark (issue 5; bench/speed.cpp, bench/run_speed.sh). Also
# EXCLUDE_FROM_ALL: bench/run_speed.sh builds it with the CLI.
add_executable(featurelines_speed EXCLUDE_FROM_ALL speed.cpp)
target_link_libraries(featurelines_speed PRIVATE featurelines featurelines_tools)
target_compile_definitions(featurelines_speed PRIVATE
  FEATURELINES_DATA_DIR="${FEATURELINES_DATA_DIR}")
target_compile_options(featurelines_speed PRIVATE ${FEATURELINES_WARNINGS})
if(CGAL_FOUND)
  target_link_libraries(featurelines_speed PRIVATE CGAL::CGAL Eigen3::Eigen)
  target_compile_definitions(featurelines_speed PRIVATE
    FEATURELINES_SPEED_WITH_CGAL CGAL_EIGEN3_ENABLED)
  target_compile_options(featurelines_speed PRIVATE
    -Wno-unused-parameter -Wno-deprecated-declarations)
endif()

# ---------------------------------------------------------------------------------------
# The paper's Tables 1 and 2 with the --paper preset (issue 14; bench/paper_tables.cpp,
# bench/run_paper_tables.sh writes bench/results/paper_tables.md).
add_executable(featurelines_paper_tables EXCLUDE_FROM_ALL paper_tables.cpp)
target_link_libraries(featurelines_paper_tables PRIVATE featurelines featurelines_tools)
target_compile_definitions(featurelines_paper_tables PRIVATE
  FEATURELINES_DATA_DIR="${FEATURELINES_DATA_DIR}" FEATURELINES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(featurelines_paper_tables PRIVATE -Wall -Wextra)

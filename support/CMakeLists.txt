# Support for tests and benchmarks: shapes, surface sampling, scoring. Not the algorithm,
# and not in the installed package (tests/install_and_consume.cmake checks that).
add_library(featurelines_tools
  src/sampling.cpp
  src/shapes.cpp
  src/evaluation.cpp
  src/paper_tables.cpp
)
target_include_directories(featurelines_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# lib/src: internal/splitmix64.h, the library's generator (header only), for the seeding.
target_include_directories(featurelines_tools PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
target_link_libraries(featurelines_tools PUBLIC featurelines PRIVATE Eigen3::Eigen nanoflann::nanoflann)
target_compile_options(featurelines_tools PRIVATE ${FEATURELINES_WARNINGS})

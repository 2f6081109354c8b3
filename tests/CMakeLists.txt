# One executable per test file, so each stage's tests build and run on their own.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(catch_main STATIC catch_main.cpp)
target_link_libraries(catch_main PUBLIC Catch2::Catch2)

set(FEATURELINES_TESTS
  test_segmentation
  test_segment_graph
  test_feature_graph
  test_pruned_mst
  test_prune_branches
  test_grow_connect
  test_clean_up
  test_polish
  test_peel
  test_outliers
  test_data_borders
  test_empty_space
  test_pipeline
  test_io
  test_tools
  test_end_to_end
  test_bad_input
)
foreach(name IN LISTS FEATURELINES_TESTS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE catch_main featurelines featurelines_tools)
    target_compile_definitions(${name} PRIVATE
      FEATURELINES_DATA_DIR="${FEATURELINES_DATA_DIR}"
      FEATURELINES_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples"
      FEATURELINES_PROGRAM="$<TARGET_FILE:featurelines_cli>")
    catch_discover_tests(${name} TEST_PREFIX "${name}: ")
  endif()
endforeach()

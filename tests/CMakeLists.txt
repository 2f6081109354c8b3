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
  test_pipeline
  test_parameters
  test_io
  test_tools
  test_end_to_end
  test_bad_input
  test_readers
  test_reliability
  test_degenerate
)
# Degenerate input must finish in time proportional to its size: a test that hangs fails
# by this limit (seconds, also under the sanitizers), never by a timed assertion.
set(FEATURELINES_TEST_TIMEOUT_test_degenerate 120)
foreach(name IN LISTS FEATURELINES_TESTS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE catch_main featurelines featurelines_tools)
    target_compile_definitions(${name} PRIVATE
      FEATURELINES_DATA_DIR="${FEATURELINES_DATA_DIR}"
      FEATURELINES_RELIABILITY_DIR="${FEATURELINES_RELIABILITY_DIR}"
      FEATURELINES_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      FEATURELINES_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples"
      FEATURELINES_PROGRAM="$<TARGET_FILE:featurelines_cli>")
    # TIMEOUT: a reader or a degenerate cloud that hangs fails its test instead of stalling
    # the suite (300 s unless the test sets its own limit above).
    set(timeout 300)
    if(DEFINED FEATURELINES_TEST_TIMEOUT_${name})
      set(timeout ${FEATURELINES_TEST_TIMEOUT_${name}})
    endif()
    catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT ${timeout})
  endif()
endforeach()

# The reproducers of ../shared/reliability about the pipeline and the outputs (the hidden
# test case of test_reliability): disabled until the branches fixing them are merged.
option(FEATURELINES_RELIABILITY_ALL
       "Also check the pipeline and output reproducers of FEATURELINES_RELIABILITY_DIR" OFF)
add_test(NAME test_reliability_pipeline_and_outputs
         COMMAND test_reliability "[pipeline]")
set_tests_properties(test_reliability_pipeline_and_outputs PROPERTIES TIMEOUT 300)
if(NOT FEATURELINES_RELIABILITY_ALL)
  set_tests_properties(test_reliability_pipeline_and_outputs PROPERTIES DISABLED TRUE)
endif()

# One executable per test file, so each stage's tests build and run on their own.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(catch_main STATIC catch_main.cpp)
target_link_libraries(catch_main PUBLIC Catch2::Catch2)

# One file per public header (lib/include/featurelines/NAME.h: test_NAME.cpp), then the
# files of behaviour across headers.
set(FEATURELINES_TESTS
  test_segmentation
  test_peel_boundaries
  test_outliers
  test_segment_graph
  test_feature_graph
  test_graph_parameters
  test_pruned_mst
  test_prune_branches
  test_grow_connect
  test_clean_up
  test_polish
  test_close_gaps
  test_refine_vertices
  test_crease_test
  test_data_borders
  test_empty_space
  test_pipeline
  test_parameters
  test_parameter_table
  test_report_json
  test_errors
  test_types
  test_mesh
  test_io
  test_write_lines
  test_output_files
  test_tools
  test_end_to_end
  test_bad_input
  test_face_loops
  test_outputs
  test_readers
  test_reliability
  test_degenerate
  test_paper
  test_invariance
  test_internal
)
# Degenerate input must finish in time proportional to its size: a test that hangs fails
# by this limit (seconds, also under the sanitizers), never by a timed assertion.
set(FEATURELINES_TEST_TIMEOUT_test_degenerate 120)
# GCC 12 reports -Wnonnull inside libstdc++'s vector<double>::assign (stl_algobase.h, a
# memmove of zero bytes from a vector that may be empty) when test_readers.cpp is inlined
# at -O2: a known false positive of that compiler, no location in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(test_readers.cpp PROPERTIES COMPILE_OPTIONS -Wno-nonnull)
endif()
foreach(name IN LISTS FEATURELINES_TESTS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE catch_main featurelines featurelines_tools)
    target_compile_options(${name} PRIVATE ${FEATURELINES_WARNINGS})
    # lib/src: internal/parallel.h, the tests' override of the parallel threshold.
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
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
# test_internal compiles the private layer's OpenMP templates (internal/block_gather.h).
if(TARGET test_internal)
  target_link_libraries(test_internal PRIVATE OpenMP::OpenMP_CXX)
endif()

# The installed package as a library user sees it (issue 13): cmake --install into a
# temporary prefix, then a separate project with find_package(featurelines 0.1 REQUIRED)
# linking featurelines::featurelines alone.
add_test(NAME package.install_and_find_package
  COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_and_consume
          -DBUILD_TYPE=$<IF:$<CONFIG:>,${CMAKE_BUILD_TYPE},$<CONFIG>>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(package.install_and_find_package PROPERTIES TIMEOUT 300)

# cpack -G DEB makes the two Debian packages, with the program, its man page and the
# library's CMake package in them (into a scratch folder; nothing is installed).
find_program(FEATURELINES_DPKG_DEB dpkg-deb)
if(FEATURELINES_DPKG_DEB)
  add_test(NAME package.cpack_deb
    COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cpack_deb
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cpack_deb.cmake)
  set_tests_properties(package.cpack_deb PROPERTIES TIMEOUT 300)
endif()

# The reproducers of ../shared/reliability about the pipeline and the outputs (the hidden
# test case of test_reliability, run on its own so that its limit is its own).
add_test(NAME test_reliability_pipeline_and_outputs
         COMMAND test_reliability "[pipeline]")
set_tests_properties(test_reliability_pipeline_and_outputs PROPERTIES TIMEOUT 300)

# Tests of the plugin (ctest -R meshlab_plugin) against the real MeshLab: meshlabserver and the GUI run from a private
# prefix in this build tree (the system's plugin folder is never touched), under xvfb-run.

# Debian's python3 (python3-minimal) first, not whatever python3 is first on the PATH.
find_program(FEATURELINES_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(FEATURELINES_PYTHON3 python3)
find_program(FEATURELINES_XVFB_RUN xvfb-run)
find_program(FEATURELINES_MESHLABSERVER meshlabserver PATHS /usr/bin NO_DEFAULT_PATH)
find_program(FEATURELINES_MESHLAB_GUI meshlab PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FEATURELINES_PYTHON3 OR NOT FEATURELINES_XVFB_RUN OR NOT FEATURELINES_MESHLABSERVER
   OR NOT FEATURELINES_MESHLAB_GUI)
  message(STATUS "featurelines: MeshLab plugin tests skipped: they need python3, xvfb-run (xvfb, xauth), /usr/bin/meshlabserver and /usr/bin/meshlab")
  return()
endif()

# Drivers: a surface-sampled cloud for the input, and the geometric/equality checker.
add_executable(plugin_make_cloud make_cloud.cpp)
target_link_libraries(plugin_make_cloud PRIVATE featurelines featurelines_tools)
add_executable(plugin_check_lines check_lines.cpp)
target_link_libraries(plugin_check_lines PRIVATE featurelines featurelines_tools)

set(_prefix "${CMAKE_CURRENT_BINARY_DIR}/meshlab-prefix")
set(_work "${CMAKE_CURRENT_BINARY_DIR}/work")
set(_mlx "${PROJECT_SOURCE_DIR}/samples/feature_lines.mlx")
set(_mlx_all "${PROJECT_SOURCE_DIR}/samples/feature_lines_all_parameters.mlx")
set(_mesh "${FEATURELINES_DATA_DIR}/fandisk_pmp.off")
set(_count 20000)
set(_cloud "${_work}/fandisk_20k.ply")
set(_runner "${FEATURELINES_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/meshlab_tests.py")

add_test(NAME meshlab_plugin.prefix
  COMMAND "${PROJECT_SOURCE_DIR}/scripts/meshlab_prefix.sh" "${_prefix}"
          "$<TARGET_FILE:filter_featurelines>")
set_tests_properties(meshlab_plugin.prefix PROPERTIES FIXTURES_SETUP meshlab_prefix)

add_test(NAME meshlab_plugin.fandisk_cloud
  COMMAND plugin_make_cloud "${_mesh}" ${_count} 1 "${_cloud}")
set_tests_properties(meshlab_plugin.fandisk_cloud PROPERTIES FIXTURES_SETUP fandisk_cloud)
file(MAKE_DIRECTORY "${_work}")

add_test(NAME meshlab_plugin.dump_lists_filter_and_parameters
  COMMAND ${_runner} dump --prefix "${_prefix}" --mlx "${_mlx}" --work "${_work}/dump")
set_tests_properties(meshlab_plugin.dump_lists_filter_and_parameters
  PROPERTIES FIXTURES_REQUIRED meshlab_prefix TIMEOUT 180)
add_test(NAME meshlab_plugin.dump_lists_all_parameters_filter
  COMMAND ${_runner} dump --prefix "${_prefix}" --mlx "${_mlx_all}" --work "${_work}/dump_all")
set_tests_properties(meshlab_plugin.dump_lists_all_parameters_filter
  PROPERTIES FIXTURES_REQUIRED meshlab_prefix TIMEOUT 180)

add_test(NAME meshlab_plugin.sample_script_equals_cli_and_finds_edges
  COMMAND ${_runner} sample --prefix "${_prefix}" --mlx "${_mlx}" --work "${_work}/sample"
          --cloud "${_cloud}" --cli "$<TARGET_FILE:featurelines_cli>"
          --checker "$<TARGET_FILE:plugin_check_lines>" --mesh "${_mesh}" --count ${_count})
set_tests_properties(meshlab_plugin.sample_script_equals_cli_and_finds_edges
  PROPERTIES FIXTURES_REQUIRED "meshlab_prefix;fandisk_cloud" TIMEOUT 900)
add_test(NAME meshlab_plugin.all_parameters_script_equals_cli
  COMMAND ${_runner} sample --prefix "${_prefix}" --mlx "${_mlx_all}" --work "${_work}/sample_all"
          --cloud "${_cloud}" --cli "$<TARGET_FILE:featurelines_cli>"
          --checker "$<TARGET_FILE:plugin_check_lines>" --mesh "${_mesh}" --count ${_count})
set_tests_properties(meshlab_plugin.all_parameters_script_equals_cli
  PROPERTIES FIXTURES_REQUIRED "meshlab_prefix;fandisk_cloud" TIMEOUT 900)

add_test(NAME meshlab_plugin.paper_script_equals_cli_paper
  COMMAND ${_runner} paper --prefix "${_prefix}"
          --mlx "${PROJECT_SOURCE_DIR}/samples/feature_lines_paper.mlx" --work "${_work}/paper"
          --cloud "${_cloud}" --cli "$<TARGET_FILE:featurelines_cli>"
          --checker "$<TARGET_FILE:plugin_check_lines>" --mesh "${_mesh}" --count ${_count})
set_tests_properties(meshlab_plugin.paper_script_equals_cli_paper
  PROPERTIES FIXTURES_REQUIRED "meshlab_prefix;fandisk_cloud" TIMEOUT 900)

add_test(NAME meshlab_plugin.bad_input_fails_without_crash
  COMMAND ${_runner} bad --prefix "${_prefix}" --mlx "${_mlx}" --work "${_work}/bad")
set_tests_properties(meshlab_plugin.bad_input_fails_without_crash
  PROPERTIES FIXTURES_REQUIRED meshlab_prefix TIMEOUT 600)

add_test(NAME meshlab_plugin.gui_starts_with_plugin
  COMMAND ${_runner} gui --prefix "${_prefix}" --work "${_work}/gui"
          --plugin "$<TARGET_FILE:filter_featurelines>" --cloud "${_cloud}")
set_tests_properties(meshlab_plugin.gui_starts_with_plugin
  PROPERTIES FIXTURES_REQUIRED "meshlab_prefix;fandisk_cloud" TIMEOUT 180)

# ctest: installs the library (component "development") into a fresh prefix, configures and
# builds tests/consumer against it with find_package(featurelines 0.1 REQUIRED), and runs it.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DBUILD_TYPE=... -P install_and_consume.cmake
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR BUILD_TYPE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_and_consume.cmake needs -D${var}=...")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer-build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" --component development)
# The tools of the tests and benchmarks are not part of the package.
file(GLOB_RECURSE installed RELATIVE "${prefix}" "${prefix}/*")
foreach(f IN LISTS installed)
  if(f MATCHES "tools|catch|featurelines_tools")
    message(FATAL_ERROR "the package installs a test tool: ${f}")
  endif()
endforeach()
if(NOT EXISTS "${prefix}/include/featurelines/version.h")
  message(FATAL_ERROR "featurelines/version.h is not installed")
endif()

# Only the fresh prefix: CMAKE_FIND_USE_PACKAGE_REGISTRY off, so nothing else is found.
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}/tests/consumer" -B "${consumer_build}"
    "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}" "-DCMAKE_PREFIX_PATH=${prefix}"
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run("${CMAKE_COMMAND}" --build "${consumer_build}")
run("${consumer_build}/consumer" "${WORK_DIR}/cube_lines.ply")
if(NOT EXISTS "${WORK_DIR}/cube_lines.ply")
  message(FATAL_ERROR "the consumer wrote no lines")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")

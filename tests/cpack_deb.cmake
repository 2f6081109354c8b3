# ctest: runs cpack -G DEB on the build into a scratch folder and checks what the two
# Debian packages hold.   cmake -DBUILD_DIR=... -DWORK_DIR=... -P cpack_deb.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND cpack -G DEB --config "${BUILD_DIR}/CPackConfig.cmake" -B "${WORK_DIR}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cpack -G DEB failed (${rc}):\n${out}\n${err}")
endif()
function(expect_in deb)
  execute_process(COMMAND dpkg-deb -c "${WORK_DIR}/${deb}" RESULT_VARIABLE rc OUTPUT_VARIABLE listing)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cannot list ${deb}")
  endif()
  foreach(path IN LISTS ARGN)
    string(FIND "${listing}" "${path}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${deb} lacks ${path}:\n${listing}")
    endif()
  endforeach()
  if(listing MATCHES "meshlab|/tools/")
    message(FATAL_ERROR "${deb} holds the MeshLab plugin or the test tools:\n${listing}")
  endif()
endfunction()
file(GLOB program_deb RELATIVE "${WORK_DIR}" "${WORK_DIR}/featurelines_0.1.0_*.deb")
file(GLOB dev_deb RELATIVE "${WORK_DIR}" "${WORK_DIR}/featurelines-dev_0.1.0_*.deb")
if(NOT program_deb OR NOT dev_deb)
  message(FATAL_ERROR "expected featurelines_0.1.0_ARCH.deb and featurelines-dev_0.1.0_ARCH.deb:\n${out}")
endif()
expect_in(${program_deb} ./usr/bin/featurelines ./usr/share/man/man1/featurelines.1
          ./usr/share/doc/featurelines/LICENSE)
expect_in(${dev_deb} ./usr/include/featurelines/pipeline.h
          ./usr/include/featurelines/version.h ./usr/lib/libfeaturelines.a
          ./usr/lib/cmake/featurelines/featurelinesConfig.cmake
          ./usr/lib/cmake/featurelines/featurelinesConfigVersion.cmake)
file(REMOVE_RECURSE "${WORK_DIR}")

cmake_minimum_required(VERSION 3.16)
project(featurelines VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Closed sharp feature lines from point clouds (Demarsin et al. 2005)")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the MeshLab plugin links the library into a module
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FEATURELINES_BUILD_TESTS "Build the Catch2 tests" ON)
option(FEATURELINES_BUILD_APPS "Build the featurelines command-line program" ON)
option(FEATURELINES_BUILD_BENCH "Build the benchmarks (the peers need libcgal-dev)" ON)
option(FEATURELINES_BUILD_PLUGIN "Build the MeshLab 2020.09 filter plugin if MeshLab is found" ON)
option(FEATURELINES_BUILD_FUZZERS "Build the libFuzzer harnesses of the readers (clang only)" OFF)
option(FEATURELINES_WERROR "Turn the warnings of our own sources into errors (scripts/test.sh, CI)" OFF)

# The warnings of our own targets (OpenMesh, Eigen, nanoflann, Catch2, Qt and MeshLab are
# included as system headers, so theirs stay out): target_compile_options(... PRIVATE
# ${FEATURELINES_WARNINGS}).
set(FEATURELINES_WARNINGS -Wall -Wextra -Wshadow -Wpedantic)
if(FEATURELINES_WERROR)
  list(APPEND FEATURELINES_WARNINGS -Werror)
endif()

# Real models with ground truth live beside the project, never inside it.
set(FEATURELINES_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of the shared test models")
# Bad-input reproducers (see its README), run through the program by test_reliability.
set(FEATURELINES_RELIABILITY_DIR "${PROJECT_SOURCE_DIR}/../shared/reliability" CACHE PATH
    "Folder of the shared bad-input reproducers")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(nanoflann REQUIRED)
find_package(OpenMP REQUIRED)

add_subdirectory(lib)
# Shapes, sampling and scoring for the tests, benchmarks and samples (not installed).
add_subdirectory(support)
if(FEATURELINES_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(FEATURELINES_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FEATURELINES_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FEATURELINES_BUILD_PLUGIN)
  add_subdirectory(plugin)
endif()
if(FEATURELINES_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# ---------------------------------------------------------------------------------------
# Debian packages (cpack -G DEB in the build folder): "featurelines" with the program and
# its man page, "featurelines-dev" with the static library, the headers and the CMake
# package. The MeshLab plugin (GPL, plugin/LICENSE) is installed on its own (component
# meshlab_plugin) and is in neither package.
include(GNUInstallDirs)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT program)
set(CPACK_PACKAGE_NAME featurelines)
set(CPACK_PACKAGE_VENDOR "featurelines")
set(CPACK_PACKAGE_CONTACT "featurelines maintainers <featurelines@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_COMPONENTS_ALL program development)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PROGRAM_PACKAGE_NAME featurelines)
set(CPACK_DEBIAN_PROGRAM_PACKAGE_SHLIBDEPS ON)  # libOpenMeshCore, libgomp, libstdc++
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME featurelines-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
# What find_package(featurelines) finds for a consumer (featurelinesConfig.cmake).
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "libopenmesh-dev, libeigen3-dev, libnanoflann-dev, libgcc-12-dev")
set(CPACK_COMPONENT_PROGRAM_DESCRIPTION
    "Command-line program: sharp feature lines of a point cloud as OBJ, PLY or DXF polylines")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION
    "C++17 library on OpenMesh containers, headers and CMake package (find_package(featurelines))")
include(CPack)

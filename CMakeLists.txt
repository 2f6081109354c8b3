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

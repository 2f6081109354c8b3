# A project of a library user, built against the INSTALLED featurelines (see
# tests/install_and_consume.cmake): find_package and the one imported target, nothing else.
cmake_minimum_required(VERSION 3.16)
project(featurelines_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(featurelines 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE featurelines::featurelines)

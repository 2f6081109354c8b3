# The MeshLab 2020.09 filter plugin (Debian bookworm's MeshLab). Built only when everything
# it needs is there; otherwise the library and its tests build without it.
#
# MeshLab ships no headers: they come from Debian's source package of the installed build,
# unpacked by scripts/meshlab_headers.sh (default folder build/_deps/meshlab-src). Point
# FEATURELINES_MESHLAB_SOURCE_DIR at the unpacked meshlab-<commit> folder to use another.

# --- What the filters show, without MeshLab ----------------------------------------------
# Names, descriptions and parameter lists of the filters, made from the library's parameter
# table, and the tool that writes the shipped scripts (samples/*.mlx). Built and tested even
# where MeshLab is missing, so that the scripts never drift from the table.
add_library(featurelines_filter_definition STATIC filter_definition.h filter_definition.cpp)
target_link_libraries(featurelines_filter_definition PUBLIC featurelines)
target_compile_options(featurelines_filter_definition PRIVATE ${FEATURELINES_WARNINGS})
add_executable(featurelines_mlx tests/make_mlx.cpp)
target_link_libraries(featurelines_mlx PRIVATE featurelines_filter_definition)
if(FEATURELINES_BUILD_TESTS)
  add_test(NAME meshlab_plugin.script_basic_matches_parameter_table
    COMMAND featurelines_mlx basic --check "${PROJECT_SOURCE_DIR}/samples/feature_lines.mlx")
  add_test(NAME meshlab_plugin.script_all_matches_parameter_table
    COMMAND featurelines_mlx all --check "${PROJECT_SOURCE_DIR}/samples/feature_lines_all_parameters.mlx")
  add_test(NAME meshlab_plugin.script_paper_matches_parameter_table
    COMMAND featurelines_mlx paper --check "${PROJECT_SOURCE_DIR}/samples/feature_lines_paper.mlx")
endif()

macro(featurelines_skip_plugin why)
  message(STATUS "featurelines: MeshLab plugin skipped: ${why}")
  return()
endmacro()

# --- MeshLab's headers ------------------------------------------------------------------
set(FEATURELINES_MESHLAB_SOURCE_DIR "" CACHE PATH
    "Unpacked MeshLab 2020.09 source (Debian's meshlab source package), from scripts/meshlab_headers.sh")
if(NOT FEATURELINES_MESHLAB_SOURCE_DIR)
  # Not given: look where scripts/meshlab_headers.sh unpacks by default (an empty value is
  # searched again at every configure, so fetching the headers later is enough).
  file(GLOB _featurelines_meshlab_candidates LIST_DIRECTORIES true
    "${CMAKE_BINARY_DIR}/_deps/meshlab-src/meshlab-*"
    "${PROJECT_SOURCE_DIR}/build/_deps/meshlab-src/meshlab-*")
  foreach(_dir IN LISTS _featurelines_meshlab_candidates)
    if(EXISTS "${_dir}/src/common/interfaces.h")
      set(FEATURELINES_MESHLAB_SOURCE_DIR "${_dir}" CACHE PATH
          "Unpacked MeshLab 2020.09 source (Debian's meshlab source package), from scripts/meshlab_headers.sh" FORCE)
      break()
    endif()
  endforeach()
endif()
if(NOT EXISTS "${FEATURELINES_MESHLAB_SOURCE_DIR}/src/common/interfaces.h"
   OR NOT EXISTS "${FEATURELINES_MESHLAB_SOURCE_DIR}/vcglib/vcg/complex/complex.h")
  featurelines_skip_plugin("no MeshLab headers (run scripts/meshlab_headers.sh, or set FEATURELINES_MESHLAB_SOURCE_DIR)")
endif()
file(STRINGS "${FEATURELINES_MESHLAB_SOURCE_DIR}/ML_VERSION" _featurelines_meshlab_version LIMIT_COUNT 1)
if(NOT _featurelines_meshlab_version STREQUAL "2020.09")
  featurelines_skip_plugin("the headers in ${FEATURELINES_MESHLAB_SOURCE_DIR} are MeshLab '${_featurelines_meshlab_version}', not 2020.09")
endif()

# --- The installed MeshLab to link against and to load the plugin ------------------------
find_library(FEATURELINES_MESHLAB_COMMON_LIBRARY meshlab-common
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/meshlab
  NO_DEFAULT_PATH
  DOC "libmeshlab-common.so of the installed MeshLab 2020.09")
if(NOT FEATURELINES_MESHLAB_COMMON_LIBRARY)
  featurelines_skip_plugin("libmeshlab-common.so not found (install the Debian package meshlab)")
endif()

find_package(Qt5 QUIET COMPONENTS Core Gui Widgets OpenGL Xml)
if(NOT Qt5_FOUND)
  featurelines_skip_plugin("Qt5 Core/Gui/Widgets/OpenGL/Xml not found (install qtbase5-dev libqt5opengl5-dev)")
endif()
find_package(GLEW QUIET)
if(NOT GLEW_FOUND)
  featurelines_skip_plugin("GLEW not found (install libglew-dev)")
endif()
find_package(OpenGL QUIET)
if(NOT OPENGL_FOUND)
  featurelines_skip_plugin("OpenGL not found (install libglew-dev, which brings libgl-dev)")
endif()

message(STATUS "featurelines: MeshLab plugin with headers from ${FEATURELINES_MESHLAB_SOURCE_DIR}")

# --- The plugin ------------------------------------------------------------------------
add_library(filter_featurelines MODULE
  filter_featurelines.h
  filter_featurelines.cpp)
set_target_properties(filter_featurelines PROPERTIES AUTOMOC ON)
# MeshLab's headers are third-party code: include them as system headers (no warnings).
target_include_directories(filter_featurelines SYSTEM PRIVATE
  "${FEATURELINES_MESHLAB_SOURCE_DIR}/src"
  "${FEATURELINES_MESHLAB_SOURCE_DIR}/vcglib")
# MeshLab 2020.09 was built with float as its scalar and with assertions on.
target_compile_definitions(filter_featurelines PRIVATE MESHLAB_SCALAR=float)
target_link_libraries(filter_featurelines PRIVATE
  featurelines_filter_definition
  featurelines
  Eigen3::Eigen
  Qt5::Core Qt5::Gui Qt5::Widgets Qt5::OpenGL Qt5::Xml
  GLEW::GLEW OpenGL::GL
  "${FEATURELINES_MESHLAB_COMMON_LIBRARY}")
target_compile_options(filter_featurelines PRIVATE ${FEATURELINES_WARNINGS})
# A module may link with unresolved symbols, which would only show when MeshLab loads it
# (and then silently skips it). Resolve everything at link time instead.
target_link_options(filter_featurelines PRIVATE -Wl,--no-undefined)

# Installed where MeshLab loads plugins: <prefix>/lib/<arch>/meshlab/plugins, the folder
# Debian's MeshLab derives from <prefix>/bin. With the prefix /usr that is the system folder
# (root needed): cmake --install BUILD --prefix /usr --component meshlab_plugin
include(GNUInstallDirs)
if(CMAKE_LIBRARY_ARCHITECTURE)
  set(_featurelines_meshlab_libdir "lib/${CMAKE_LIBRARY_ARCHITECTURE}")
else()
  set(_featurelines_meshlab_libdir "${CMAKE_INSTALL_LIBDIR}")
endif()
set(FEATURELINES_MESHLAB_PLUGIN_DIR "${_featurelines_meshlab_libdir}/meshlab/plugins" CACHE STRING
    "Where the MeshLab plugin is installed, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS filter_featurelines
  LIBRARY DESTINATION "${FEATURELINES_MESHLAB_PLUGIN_DIR}" COMPONENT meshlab_plugin)

# --- Tests against the real MeshLab -------------------------------------------------------
if(FEATURELINES_BUILD_TESTS AND TARGET featurelines_cli)
  add_subdirectory(tests)
elseif(FEATURELINES_BUILD_TESTS)
  message(STATUS "featurelines: MeshLab plugin tests skipped: they need the command-line program (FEATURELINES_BUILD_APPS)")
endif()

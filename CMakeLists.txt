cmake_minimum_required(VERSION 3.16)
project(HexCut VERSION 0.1.0 LANGUAGES CXX)

# include/hexcut/Version.hh is what programs print: it must say the project's version
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/hexcut/Version.hh _hexcut_vline REGEX "HEXCUT_VERSION_STRING")
if(NOT _hexcut_vline MATCHES "\"${PROJECT_VERSION}\"")
  message(FATAL_ERROR "include/hexcut/Version.hh (${_hexcut_vline}) differs from project version ${PROJECT_VERSION}")
endif()

# Tests, examples and benchmarks default to ON only when hexcut is the top-level project.
set(_hexcut_top OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(_hexcut_top ON)
endif()
option(HEXCUT_BUILD_TESTS "Build the doctest suite" ${_hexcut_top})
option(HEXCUT_BUILD_EXAMPLES "Build the example programs" ${_hexcut_top})
option(HEXCUT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${_hexcut_top})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(HEXCUT_CCACHE ccache)
if(HEXCUT_CCACHE AND _hexcut_top)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${HEXCUT_CCACHE})
endif()

# -DHEXCUT_SANITIZE=address,undefined builds everything under those sanitizers (scripts/test.sh
# runs the core and kernel suites and the fuzz regression corpus so).
set(HEXCUT_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
if(HEXCUT_SANITIZE)
  add_compile_options(-fsanitize=${HEXCUT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${HEXCUT_SANITIZE})
endif()

# -DHEXCUT_WITH_CGAL=OFF (or -DCMAKE_DISABLE_FIND_PACKAGE_CGAL=ON) builds the core only: no CGAL
# lookup, no hexcut::cgal, and what needs it (the kernel tests, the example programs, the cutting
# benchmarks, the command-line checks) is skipped.
option(HEXCUT_WITH_CGAL "Build hexcut::cgal (the CGAL kernel) and the programs that use it" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(hexcut_dependencies)

# --- hexcut::hexcut: the header-only core (Eigen + OpenMesh, no CGAL) ---------------------------
add_library(hexcut INTERFACE)
add_library(hexcut::hexcut ALIAS hexcut)
target_compile_features(hexcut INTERFACE cxx_std_17)
target_include_directories(hexcut INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# hexcut_openmesh (build tree) / hexcut::openmesh (installed, made by hexcutConfig.cmake) wrap
# whichever OpenMesh target the consumer's OpenMesh provides.
target_link_libraries(hexcut INTERFACE Eigen3::Eigen
  $<BUILD_INTERFACE:hexcut_openmesh> $<INSTALL_INTERFACE:hexcut::openmesh>)
if(HEXCUT_WITH_TBB)
  target_link_libraries(hexcut INTERFACE TBB::tbb)
  target_compile_definitions(hexcut INTERFACE HEXCUT_WITH_TBB)
endif()
# OpenMesh's headers need this to pull in their template bodies.
target_compile_definitions(hexcut INTERFACE _USE_MATH_DEFINES)

# --- hexcut::cgal: the CGAL intersection kernel (only headers under Kernel/Cgal include CGAL) ---
if(HEXCUT_WITH_CGAL)
  add_library(hexcut_cgal INTERFACE)
  add_library(hexcut::cgal ALIAS hexcut_cgal)
  # (CGAL 5's config makes CGAL::CGAL an ALIAS of its imported target CGAL, so the exported
  # link reads "CGAL"; the installed config runs find_dependency(CGAL), which defines it.)
  target_link_libraries(hexcut_cgal INTERFACE hexcut CGAL::CGAL)
  target_compile_definitions(hexcut_cgal INTERFACE CGAL_DISABLE_ROUNDING_MATH_CHECK)
  set_target_properties(hexcut_cgal PROPERTIES EXPORT_NAME cgal)
else()
  message(STATUS "hexcut: HEXCUT_WITH_CGAL is OFF: core only, hexcut::cgal and its users are skipped")
endif()

# --- hexcut_exodus: Exodus II support for the CLI and the tests (build tree only) ---------------
add_library(hexcut_exodus INTERFACE)
if(HEXCUT_WITH_EXODUS)
  target_include_directories(hexcut_exodus INTERFACE ${HEXCUT_EXODUS_INCLUDE_DIR})
  target_link_libraries(hexcut_exodus INTERFACE ${HEXCUT_EXODUS_LIBRARY} ${HEXCUT_NETCDF_LIBRARY})
  target_compile_definitions(hexcut_exodus INTERFACE HEXCUT_WITH_EXODUS)
endif()

include(hexcut_install)

# --- API documentation: `cmake --build build --target docs` (when doxygen is installed) ---
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME hexcut)
  set(DOXYGEN_PROJECT_BRIEF "Cut an all-hex mesh with a tool, exactly")
  set(DOXYGEN_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/docs)
  set(DOXYGEN_USE_MDFILE_AS_MAINPAGE README.md)
  set(DOXYGEN_EXTRACT_ALL YES)          # many members are documented by their one-line comment
  set(DOXYGEN_EXCLUDE_PATTERNS "*/internal/*")
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)
  set(DOXYGEN_QUIET YES)
  doxygen_add_docs(docs ${CMAKE_CURRENT_SOURCE_DIR}/include/hexcut ${CMAKE_CURRENT_SOURCE_DIR}/docs/Concepts ${CMAKE_CURRENT_SOURCE_DIR}/README.md
                   WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} COMMENT "hexcut API documentation")
endif()

if(HEXCUT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEXCUT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(HEXCUT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

cmake_minimum_required(VERSION 3.25)
project(wavefront_nori LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every dependency is a Debian package (tools/setup installs them).
find_package(embree 3 REQUIRED)
find_package(hwy REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(pugixml REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(PNG REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# No contraction of a * b + c into FMA: GCC contracts by default on targets that have FMA, so
# the SIMD kernels differed from the scalar formulas they mirror (light sampling: up to 7.7e-5
# per pixel on the Cornell box; 0 without contraction). Explicit MulAdd still fuses.
add_compile_options(-ffp-contract=off)
include(cmake/sanitizers.cmake)

# BSDF types compiled into the kernels. A reduced set exists to measure what the other kernels
# cost a scene that does not use them (tools/speed_lean.sh); scenes naming a left-out type fail
# to load. The names come from the registry (core/bsdf_types.h, WF_BSDF_LIST); only a reduced
# build gets a definition (WF_BSDF_TYPES_COMPILED), so the full build's flags do not change.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/bsdf_types.h)
file(READ ${CMAKE_SOURCE_DIR}/core/bsdf_types.h WF_BSDF_REGISTRY)
string(REGEX MATCHALL "\n  X\\([A-Za-z]+, [a-z_]+," WF_BSDF_ROWS "${WF_BSDF_REGISTRY}")
set(WF_ALL_BSDF_TYPES "")
foreach(row IN LISTS WF_BSDF_ROWS)
  string(REGEX REPLACE "^\n  X\\([A-Za-z]+, ([a-z_]+),$" "\\1" name "${row}")
  list(APPEND WF_ALL_BSDF_TYPES ${name})
endforeach()
set(WF_BSDF_TYPES "${WF_ALL_BSDF_TYPES}" CACHE STRING "BSDF types compiled into the kernels (;-list)")
if(NOT WF_BSDF_TYPES)
  message(FATAL_ERROR "WF_BSDF_TYPES is empty (give at least one of: ${WF_ALL_BSDF_TYPES})")
endif()
foreach(type IN LISTS WF_BSDF_TYPES)
  if(NOT type IN_LIST WF_ALL_BSDF_TYPES)
    message(FATAL_ERROR "WF_BSDF_TYPES: unknown BSDF type '${type}' (known: ${WF_ALL_BSDF_TYPES})")
  endif()
endforeach()
foreach(type IN LISTS WF_ALL_BSDF_TYPES)
  if(NOT type IN_LIST WF_BSDF_TYPES)
    set(WF_BSDF_REDUCED ON)
  endif()
endforeach()
if(WF_BSDF_REDUCED)
  list(JOIN WF_BSDF_TYPES "," WF_BSDF_TYPES_COMPILED)
  add_compile_definitions(WF_BSDF_TYPES_COMPILED="${WF_BSDF_TYPES_COMPILED}")
endif()

# Warnings for our own code only.
add_library(project_warnings INTERFACE)
target_compile_options(project_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter)

# Where the shared Nori data lives (tests skip when it is absent).
set(NORI_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared/nori" CACHE PATH "Nori scenes and references")
set(PROJECT_DATA_DIR "${CMAKE_SOURCE_DIR}/data")

add_subdirectory(core)
add_subdirectory(scene)
add_subdirectory(kernels)
add_subdirectory(tools)

include(CTest)
if(BUILD_TESTING AND WF_BSDF_REDUCED)
  # The statistical tests and test scenes use every BSDF type.
  message(STATUS "WF_BSDF_TYPES=${WF_BSDF_TYPES} leaves BSDF types out: BUILD_TESTING set OFF (tests need all five)")
  set(BUILD_TESTING OFF)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
  add_subdirectory(tests/fuzz fuzz)
endif()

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
# Sanitizer and fuzzing builds (clang; tools/ci_sanitizers.sh and tools/fuzz.sh configure them
# in their own build folders). WF_SANITIZE instruments every target with AddressSanitizer and
# UndefinedBehaviorSanitizer, any finding fatal; WF_FUZZ builds the harnesses of tests/fuzz/ as
# libFuzzer programs (tests/fuzz/CMakeLists.txt adds libFuzzer's coverage instrumentation to the
# libraries they exercise).
option(WF_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WF_FUZZ "build the libFuzzer harnesses of tests/fuzz/ (needs clang and WF_SANITIZE)" OFF)
if(WF_FUZZ AND NOT (WF_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang"))
  message(FATAL_ERROR "WF_FUZZ needs clang (CXX=clang++) and WF_SANITIZE=ON")
endif()
if(WF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # The SIMD kernels for the build machine's own Highway target only: with every target
  # compiled, UndefinedBehaviorSanitizer takes over a quarter of an hour on one kernel file
  # (core/bsdf_simd.cpp: 145 s without -g, 8 s for one target). The release build and its tests
  # cover the other targets; a sanitizer build runs where it is built.
  add_compile_options(-march=native -DHWY_COMPILE_ONLY_STATIC=1)
  # Line tables are all a sanitizer report's stack needs (file:line): full debug information
  # costs 10-15% more compile time per file here.
  add_compile_options(-gline-tables-only)
  # -O1 after the build type's -O2: the instrumented SIMD kernels compile in 0.7x the time
  # (kernels/bsdf_kernels.cpp: 50 s against 70 s with both sanitizers).
  add_compile_options(-O1)
endif()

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

# Sanitizer and fuzzing builds (clang; tools/ci_sanitizers.sh and tools/fuzz.sh configure them
# in their own build folders). WF_SANITIZE instruments every target with AddressSanitizer and
# UndefinedBehaviorSanitizer, any finding fatal; WF_FUZZ builds the harnesses of fuzz/ as
# libFuzzer programs (fuzz/CMakeLists.txt adds libFuzzer's coverage instrumentation to the
# libraries they exercise).
option(WF_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WF_FUZZ "build the libFuzzer harnesses of fuzz/ (needs clang and WF_SANITIZE)" OFF)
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
endif()

# Fuzz harnesses, one per loader entry point (see docs/testing.md, Fuzzing). Every build makes
# <harness>_replay, which runs inputs through the harness without libFuzzer: ctest replays the
# kept regression inputs (data/fuzz/<harness>/) and the seed files with it. With WF_FUZZ
# (clang, tools/fuzz.sh) each harness is also a libFuzzer program, <harness>_fuzzer.
set(WF_FUZZ_HARNESSES scene_xml obj exr png)
if(WF_FUZZ)
  # libFuzzer's coverage instrumentation on the code the harnesses reach (the loaders and what a
  # loaded scene goes through), not on the tests and tools, which no fuzzer runs.
  foreach(lib core scene kernels)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
endif()
foreach(h IN LISTS WF_FUZZ_HARNESSES)
  add_executable(${h}_replay ${h}_fuzz.cpp replay_main.cpp)
  target_link_libraries(${h}_replay PRIVATE kernels project_warnings)
  if(WF_FUZZ)
    add_executable(${h}_fuzzer ${h}_fuzz.cpp)
    target_link_libraries(${h}_fuzzer PRIVATE kernels project_warnings)
    target_link_options(${h}_fuzzer PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

# The replays: kept cases first, then the seeds (the shared folder is skipped when absent).
set(seeds_scene_xml --ext .xml ${PROJECT_DATA_DIR}/scenes ${PROJECT_DATA_DIR}/tests ${PROJECT_DATA_DIR}/bench
    ${NORI_SHARED_DIR}/scenes)
set(seeds_obj --ext .obj ${PROJECT_DATA_DIR}/meshes ${PROJECT_DATA_DIR}/scenes ${PROJECT_DATA_DIR}/tests/meshes)
set(seeds_exr --ext .exr ${PROJECT_DATA_DIR}/references)
set(seeds_png --ext .png ${PROJECT_DATA_DIR}/readme ${NORI_SHARED_DIR}/references/png)
foreach(h IN LISTS WF_FUZZ_HARNESSES)
  add_test(NAME fuzz_replay_${h} COMMAND ${h}_replay ${PROJECT_DATA_DIR}/fuzz/${h} ${seeds_${h}})
  set_tests_properties(fuzz_replay_${h} PROPERTIES LABELS fast TIMEOUT 120)
endforeach()

# One GoogleTest executable per topic; ctest labels: fast (unit), stat (statistical), image.
include(GoogleTest)

# wf_add_test(NAME <name> SOURCES <files...> LIBS <libs...> LABEL <fast|stat|image>)
function(wf_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main project_warnings)
  target_compile_definitions(${T_NAME} PRIVATE
    NORI_SHARED_DIR="${NORI_SHARED_DIR}" PROJECT_DATA_DIR="${PROJECT_DATA_DIR}")
  # A per-test timeout keeps a hung case from eating the CI budget.
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS ${T_LABEL} TIMEOUT 300 DISCOVERY_TIMEOUT 60)
  # The sanitizer build runs only the fast label (tools/ci_sanitizers.sh): the others stay unbuilt.
  if(WF_SANITIZE AND NOT T_LABEL STREQUAL "fast")
    set_target_properties(${T_NAME} PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endfunction()

# Tests are listed here, one line each.
wf_add_test(NAME film_test SOURCES film_test.cpp LIBS core LABEL fast)
wf_add_test(NAME film_grid_test SOURCES film_grid_test.cpp LIBS core LABEL fast)
wf_add_test(NAME entry_access_test SOURCES entry_access_test.cpp LIBS kernels LABEL fast)
wf_add_test(NAME ended_paths_test SOURCES ended_paths_test.cpp LIBS kernels LABEL fast)
wf_add_test(NAME compact_hits_test SOURCES compact_hits_test.cpp LIBS kernels LABEL fast)
wf_add_test(NAME srgb8_test SOURCES srgb8_test.cpp LIBS core LABEL fast)
wf_add_test(NAME image_test SOURCES image_test.cpp LIBS core LABEL fast)
wf_add_test(NAME rng_test SOURCES rng_test.cpp LIBS core LABEL fast)
wf_add_test(NAME sampler_test SOURCES sampler_test.cpp LIBS core LABEL fast)
wf_add_test(NAME chi2_test_test SOURCES chi2_test_test.cpp LIBS analysis core LABEL stat)
wf_add_test(NAME warp_test SOURCES warp_test.cpp LIBS analysis core LABEL stat)
wf_add_test(NAME render_test SOURCES render_test.cpp LIBS analysis kernels LABEL image)
wf_add_test(NAME scene_loader_test SOURCES scene_loader_test.cpp LIBS scene LABEL fast)
wf_add_test(NAME camera_test SOURCES camera_test.cpp LIBS kernels LABEL fast)
wf_add_test(NAME compaction_test SOURCES compaction_test.cpp LIBS core LABEL fast)
wf_add_test(NAME bsdf_chi2_test SOURCES bsdf_chi2_test.cpp LIBS analysis stat_runner LABEL stat)
wf_add_test(NAME bsdf_hard_cases_test SOURCES bsdf_hard_cases_test.cpp LIBS scene LABEL stat)
add_library(reference_path_tracer STATIC reference_path_tracer.cpp)
target_link_libraries(reference_path_tracer PUBLIC kernels PRIVATE project_warnings)
wf_add_test(NAME path_tracer_test SOURCES path_tracer_test.cpp LIBS analysis reference_path_tracer LABEL stat)
wf_add_test(NAME sampler_render_test SOURCES sampler_render_test.cpp LIBS analysis kernels LABEL stat)
wf_add_test(NAME integrator_ttest_test SOURCES integrator_ttest_test.cpp LIBS analysis kernels LABEL stat)
wf_add_test(NAME hard_case_render_test SOURCES hard_case_render_test.cpp LIBS analysis kernels LABEL image)
wf_add_test(NAME bsdf_simd_test SOURCES bsdf_simd_test.cpp LIBS scene LABEL fast)
# One ctest for the whole program: its cases share the renders (a process renders each scene and
# seed once), which per-case discovery would repeat in every case's process.
add_executable(regression_test regression_test.cpp)
target_link_libraries(regression_test PRIVATE regression_suite GTest::gtest GTest::gtest_main project_warnings)
target_compile_definitions(regression_test PRIVATE
  NORI_SHARED_DIR="${NORI_SHARED_DIR}" PROJECT_DATA_DIR="${PROJECT_DATA_DIR}")
add_test(NAME regression_test COMMAND regression_test)
set_tests_properties(regression_test PROPERTIES LABELS image TIMEOUT 300)
if(WF_SANITIZE)  # as wf_add_test leaves the sanitizer build's unrun tests unbuilt
  set_target_properties(regression_test PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
wf_add_test(NAME pixel_statistics_test SOURCES pixel_statistics_test.cpp LIBS analysis core LABEL fast)
wf_add_test(NAME render_provenance_test SOURCES render_provenance_test.cpp LIBS analysis core LABEL fast)
add_test(NAME imgdiff_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/imgdiff_cli_test.sh
         $<TARGET_FILE:imgdiff> $<TARGET_FILE:render> ${PROJECT_DATA_DIR})
set_tests_properties(imgdiff_cli_test PROPERTIES LABELS image TIMEOUT 60)
wf_add_test(NAME stattest_files_test SOURCES stattest_files_test.cpp LIBS stat_runner LABEL stat)
wf_add_test(NAME merge_test SOURCES merge_test.cpp LIBS kernels LABEL image)
wf_add_test(NAME sample_record_test SOURCES sample_record_test.cpp LIBS core LABEL fast)
wf_add_test(NAME partial_header_test SOURCES partial_header_test.cpp LIBS scene LABEL fast)
wf_add_test(NAME ray_offset_test SOURCES ray_offset_test.cpp LIBS kernels LABEL fast)
wf_add_test(NAME resolve_hits_test SOURCES resolve_hits_test.cpp LIBS kernels LABEL fast)
wf_add_test(NAME svg_plot_test SOURCES svg_plot_test.cpp LIBS svg_plot LABEL fast)
add_test(NAME convergence_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/convergence_cli_test.sh
         $<TARGET_FILE:convergence> ${PROJECT_DATA_DIR} $<TARGET_FILE:render>)
set_tests_properties(convergence_cli_test PROPERTIES LABELS image TIMEOUT 60)
wf_add_test(NAME batch_report_test SOURCES batch_report_test.cpp LIBS render_batch tool_support LABEL fast)
add_test(NAME render_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.sh
         $<TARGET_FILE:render> ${PROJECT_DATA_DIR} $<TARGET_FILE:merge>)
set_tests_properties(render_cli_test PROPERTIES LABELS image TIMEOUT 60)
add_test(NAME render_resume_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_resume_cli_test.sh
         $<TARGET_FILE:render> $<TARGET_FILE:merge> $<TARGET_FILE:imgdiff> ${PROJECT_DATA_DIR})
set_tests_properties(render_resume_cli_test PROPERTIES LABELS image TIMEOUT 120)
add_test(NAME merge_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/merge_cli_test.sh
         $<TARGET_FILE:render> $<TARGET_FILE:merge> $<TARGET_FILE:imgdiff> ${PROJECT_DATA_DIR})
set_tests_properties(merge_cli_test PROPERTIES LABELS image TIMEOUT 120)
# Render farms (label farm): a one-node Slurm cluster started by the test (root, slurm-wlm and
# munge: skipped otherwise), and the README's GNU parallel recipe (skipped without parallel).
add_test(NAME farm_slurm_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm_slurm_test.sh
         $<TARGET_FILE_DIR:render> ${PROJECT_DATA_DIR} ${PROJECT_SOURCE_DIR}/tools/slurm-render)
set_tests_properties(farm_slurm_test PROPERTIES LABELS farm TIMEOUT 900 SKIP_RETURN_CODE 77)
add_test(NAME farm_parallel_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm_parallel_test.sh
         $<TARGET_FILE_DIR:render> ${PROJECT_DATA_DIR})
set_tests_properties(farm_parallel_test PROPERTIES LABELS farm TIMEOUT 120 SKIP_RETURN_CODE 77)
add_test(NAME bench_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_cli_test.sh
         $<TARGET_FILE:bench> ${PROJECT_DATA_DIR})
set_tests_properties(bench_cli_test PROPERTIES LABELS image TIMEOUT 120)
wf_add_test(NAME convergence_run_test SOURCES convergence_run_test.cpp LIBS convergence_run LABEL fast)
wf_add_test(NAME compiled_bsdfs_test SOURCES compiled_bsdfs_test.cpp LIBS scene LABEL fast)
wf_add_test(NAME simd_math_test SOURCES simd_math_test.cpp LIBS analysis kernels LABEL fast)
add_test(NAME render_math_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_math_cli_test.sh
         $<TARGET_FILE:render> $<TARGET_FILE:imgdiff> ${PROJECT_DATA_DIR})
set_tests_properties(render_math_cli_test PROPERTIES LABELS image TIMEOUT 60)
add_test(NAME speed_lean_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/speed_lean_cli_test.sh
         ${CMAKE_SOURCE_DIR}/tools/speed_lean.sh)
set_tests_properties(speed_lean_cli_test PROPERTIES LABELS fast TIMEOUT 20)
wf_add_test(NAME path_termination_test SOURCES path_termination_test.cpp LIBS kernels LABEL fast)
wf_add_test(NAME eth_dialect_test SOURCES eth_dialect_test.cpp LIBS analysis kernels LABEL stat)
wf_add_test(NAME light_choice_test SOURCES light_choice_test.cpp LIBS kernels LABEL fast)
wf_add_test(NAME sphere_test SOURCES sphere_test.cpp LIBS analysis kernels LABEL stat)
add_test(NAME tools_scripts_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools_scripts_cli_test.sh ${CMAKE_SOURCE_DIR}/tools)
set_tests_properties(tools_scripts_cli_test PROPERTIES LABELS fast TIMEOUT 30)
wf_add_test(NAME bounded_inputs_test SOURCES bounded_inputs_test.cpp LIBS kernels LABEL fast)
add_test(NAME input_checks_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/input_checks_cli_test.sh
         $<TARGET_FILE_DIR:render> ${PROJECT_DATA_DIR})
set_tests_properties(input_checks_cli_test PROPERTIES LABELS fast TIMEOUT 120)
wf_add_test(NAME texture_test SOURCES texture_test.cpp LIBS kernels LABEL fast)
wf_add_test(NAME texture_render_test SOURCES texture_render_test.cpp LIBS analysis kernels LABEL stat)

# Command-line programs. Each is a thin main over the libraries.
add_subdirectory(analysis)
add_library(tool_support STATIC progress.cpp)
target_link_libraries(tool_support PUBLIC core PRIVATE fmt::fmt project_warnings)
# render's batches: inputs (directories, lists) and the summary table / CSV / JSON report.
add_library(render_batch STATIC batch_inputs.cpp batch_report.cpp)
target_link_libraries(render_batch PUBLIC scene core PRIVATE fmt::fmt project_warnings)

add_executable(render render.cpp render_signals.cpp render_limits.cpp render_output.cpp render_resume.cpp)
target_link_libraries(render PRIVATE kernels render_batch tool_support CLI11::CLI11 TBB::tbb fmt::fmt project_warnings)

add_executable(bench bench.cpp bench_queues.cpp bench_stages.cpp bench_math.cpp bench_rng.cpp)
target_link_libraries(bench PRIVATE kernels benchmark::benchmark TBB::tbb project_warnings)
target_compile_definitions(bench PRIVATE NORI_SHARED_DIR="${NORI_SHARED_DIR}" PROJECT_DATA_DIR="${PROJECT_DATA_DIR}")
add_executable(warptest warptest.cpp warptest_plot.cpp bitmap_font.cpp)
target_link_libraries(warptest PRIVATE stat_runner analysis core CLI11::CLI11 project_warnings)

add_executable(imgdiff imgdiff.cpp)
target_link_libraries(imgdiff PRIVATE analysis core CLI11::CLI11 project_warnings)
add_library(stat_runner STATIC stat_runner.cpp stat_references.cpp stat_quadrature.cpp)
target_link_libraries(stat_runner PUBLIC analysis scene core PRIVATE fmt::fmt project_warnings)
add_executable(stattest stattest.cpp)
target_link_libraries(stattest PRIVATE stat_runner kernels scene core CLI11::CLI11 fmt::fmt project_warnings)

add_executable(merge merge.cpp)
target_link_libraries(merge PRIVATE core CLI11::CLI11 fmt::fmt project_warnings)

add_library(svg_plot STATIC svg_plot.cpp)
target_link_libraries(svg_plot PUBLIC core PRIVATE fmt::fmt project_warnings)
add_library(convergence_run STATIC convergence_run.cpp)
target_link_libraries(convergence_run PUBLIC analysis kernels PRIVATE fmt::fmt project_warnings)
add_executable(convergence convergence.cpp bitmap_font.cpp)
target_link_libraries(convergence PRIVATE convergence_run svg_plot CLI11::CLI11 TBB::tbb fmt::fmt project_warnings)
# The regression suite's settings and inputs, and the tool that measures its false alarms and power.
add_library(regression_suite STATIC regression_suite.cpp)
target_link_libraries(regression_suite PUBLIC analysis kernels core PRIVATE fmt::fmt project_warnings)
add_executable(calibrate_imgdiff calibrate_imgdiff.cpp)
target_link_libraries(calibrate_imgdiff PRIVATE regression_suite scene CLI11::CLI11 fmt::fmt project_warnings)
target_compile_definitions(calibrate_imgdiff PRIVATE PROJECT_DATA_DIR="${PROJECT_DATA_DIR}")

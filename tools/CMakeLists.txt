# Command-line programs. Each is a thin main over the libraries.
add_library(tool_support STATIC progress.cpp)
target_link_libraries(tool_support PUBLIC core PRIVATE project_warnings)

add_executable(render render.cpp)
target_link_libraries(render PRIVATE kernels tool_support CLI11::CLI11 TBB::tbb fmt::fmt project_warnings)

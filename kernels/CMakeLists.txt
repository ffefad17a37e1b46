# kernels: one wavefront stage per file, the scheduler and the integrator plans.
file(GLOB KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kernels STATIC ${KERNEL_SOURCES})
target_link_libraries(kernels PUBLIC scene core PRIVATE embree project_warnings)

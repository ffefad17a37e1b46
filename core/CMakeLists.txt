# core: maths, colour, rng, sampling, queues, parallel helpers, images, film.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(core STATIC ${CORE_SOURCES})
target_include_directories(core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(core PUBLIC hwy::hwy TBB::tbb fmt::fmt
                      PRIVATE OpenEXR::OpenEXR PNG::PNG project_warnings)

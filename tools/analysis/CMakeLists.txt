# analysis: the statistics and image comparisons the tools and tests judge renders by (t and
# chi-square tests, imgdiff's statistical comparison, metrics, heatmaps, render provenance, and
# the per-sample statistics of whole-scene estimators). Not part of the renderer.
file(GLOB ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(analysis STATIC ${ANALYSIS_SOURCES})
target_link_libraries(analysis PUBLIC kernels core PRIVATE fmt::fmt project_warnings)

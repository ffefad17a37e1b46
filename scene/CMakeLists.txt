# scene: Nori XML parsing, plugin table, OBJ loading, scene description, features.
file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(scene STATIC ${SCENE_SOURCES})
target_link_libraries(scene PUBLIC core
                      PRIVATE pugixml::pugixml tinyobjloader::tinyobjloader project_warnings)

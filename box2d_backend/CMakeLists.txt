# shaker_box2d: the same scene on Debian's Box2D 2.4.1 (system library, no vendored copy).
file(GLOB_RECURSE BOX2D_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(shaker_box2d STATIC ${BOX2D_SOURCES})
target_include_directories(shaker_box2d PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(shaker_box2d PUBLIC shaker_core box2d::box2d)

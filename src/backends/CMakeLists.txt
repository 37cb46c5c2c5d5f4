# shaker_backends: THE table of backends (native, box2d), the one place that sees both.
file(GLOB BACKENDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(shaker_backends STATIC ${BACKENDS_SOURCES})
target_link_libraries(shaker_backends PUBLIC shaker_core shaker_native shaker_box2d)

# shaker_app: the command line (a library so tests can reach its commands);
# the shaker executable is main.cpp alone.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(shaker_app STATIC ${APP_SOURCES})
target_include_directories(shaker_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(shaker_app PUBLIC shaker_report CLI11::CLI11)
add_executable(shaker main.cpp)
target_link_libraries(shaker PRIVATE shaker_app)
set_target_properties(shaker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

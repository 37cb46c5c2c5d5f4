# shaker_core: the scene, contact laws, backend interface, observers, runner and reports.
# It never includes Box2D.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/contact/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/backend/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/observe/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/run/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/util/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
add_library(shaker_core STATIC ${CORE_SOURCES})
target_include_directories(shaker_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(shaker_core PUBLIC JSON_DIAGNOSTICS=1
  SHAKER_VERSION="${PROJECT_VERSION}" SHAKER_BUILD_FLAGS="${SHAKER_BUILD_FLAGS}")
target_include_directories(shaker_core PRIVATE ${SHAKER_GENERATED_DIR})
add_dependencies(shaker_core shaker_git_describe)
target_link_libraries(shaker_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)

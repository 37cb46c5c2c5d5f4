# The layers below the backends, one library: util < scene/contact < backend < observe < run <
# results, bench (each may include only the layers below it; tests/architecture/layering_test.cpp
# checks every #include). It never includes Box2D, a backend, a study or the report.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/util/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/contact/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/backend/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/observe/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/run/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/results/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
add_library(shaker_core STATIC ${CORE_SOURCES})
target_include_directories(shaker_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(shaker_core PUBLIC JSON_DIAGNOSTICS=1
  SHAKER_VERSION="${PROJECT_VERSION}" SHAKER_BUILD_FLAGS="${SHAKER_BUILD_FLAGS}")
target_include_directories(shaker_core PRIVATE ${SHAKER_GENERATED_DIR})
add_dependencies(shaker_core shaker_git_describe)
target_link_libraries(shaker_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
# Boost.Math (header-only): the t and F distributions of the seed pooling (results/combined.cpp).
target_link_libraries(shaker_core PRIVATE Boost::headers)

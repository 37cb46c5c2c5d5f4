# shaker_native: our soft-sphere DEM (the paper's contact model and the others of the table).
file(GLOB_RECURSE NATIVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(shaker_native STATIC ${NATIVE_SOURCES})
target_include_directories(shaker_native PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(shaker_native PUBLIC shaker_core)
if(SHAKER_OPENMP)
  target_link_libraries(shaker_native PUBLIC OpenMP::OpenMP_CXX)
  target_compile_definitions(shaker_native PUBLIC SHAKER_HAVE_OPENMP=1)
endif()

# shaker_study: the studies built on runs: contact precision, stability map, claims, work-precision.
file(GLOB_RECURSE STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(shaker_study STATIC ${STUDY_SOURCES})
target_link_libraries(shaker_study PUBLIC shaker_backends)

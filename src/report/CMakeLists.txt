# shaker_report: figures, tables and the HTML/Markdown/CSV rendering of finished runs and studies.
file(GLOB REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(shaker_report STATIC ${REPORT_SOURCES})
target_link_libraries(shaker_report PUBLIC shaker_study)

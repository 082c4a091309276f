file(GLOB EVOPROG_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(evoprog_cli ${EVOPROG_CLI_SOURCES})
set_target_properties(evoprog_cli PROPERTIES OUTPUT_NAME evoprog)
target_link_libraries(evoprog_cli PRIVATE evoprog evoprog_warnings CLI11::CLI11 fmt::fmt)

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(polydem ${app_sources})
target_compile_definitions(polydem PRIVATE POLYDEM_VERSION="${PROJECT_VERSION}" POLYDEM_GIT_HASH="${POLYDEM_GIT_HASH}")
target_link_libraries(polydem PRIVATE polydem::geometry polydem::contact polydem::bench polydem::sim CLI11::CLI11 fmt::fmt polydem_warnings)

file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(polydem_test_support STATIC ${support_sources})
target_include_directories(polydem_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polydem_test_support PUBLIC polydem::core GTest::gtest PRIVATE polydem_warnings)

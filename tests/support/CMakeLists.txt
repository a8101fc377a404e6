add_library(polydem_test_support INTERFACE)
target_include_directories(polydem_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polydem_test_support INTERFACE polydem::bench GTest::gtest)

# Verification tests (label verification): the engine against closed-form results, each with its
# tolerance stated in the test file's header.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_verification ${sources})
target_link_libraries(test_verification PRIVATE polydem::sim polydem_test_support GTest::gtest_main polydem_warnings)
# Suites named Long* (full-size or target versions of CI tests) get label long instead (not in CI).
gtest_discover_tests(test_verification TEST_FILTER "-Long*" PROPERTIES LABELS verification TIMEOUT 600
                     DISCOVERY_TIMEOUT 60)
gtest_discover_tests(test_verification TEST_FILTER "Long*" PROPERTIES LABELS long TIMEOUT 1800
                     DISCOVERY_TIMEOUT 60)

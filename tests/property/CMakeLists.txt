# Property tests: fast paths against their brute-force references on many random inputs.
add_executable(test_property test_detector_property.cpp pose_generator.cpp)
target_include_directories(test_property PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/contact)
target_link_libraries(test_property PRIVATE polydem::contact polydem::geometry polydem_test_support GTest::gtest_main
                                            polydem_warnings)
gtest_discover_tests(test_property PROPERTIES LABELS property DISCOVERY_TIMEOUT 60)

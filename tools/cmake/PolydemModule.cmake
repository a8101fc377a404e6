# polydem_module(NAME DEPS ...): one library per module, sources globbed from src/NAME,
# public headers in include/polydem/NAME. Link only to modules below (DESIGN.md §2).
function(polydem_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(polydem_${name} ${sources})
  add_library(polydem::${name} ALIAS polydem_${name})
  target_include_directories(polydem_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(polydem_${name} PUBLIC ${ARG_DEPS} PRIVATE polydem_warnings ${ARG_PRIVATE_DEPS})
endfunction()

# polydem_unit_tests(MODULE DEPS ...): one gtest executable per tests/unit/MODULE, label unit.
function(polydem_unit_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${module} ${sources})
  target_link_libraries(test_${module} PRIVATE ${ARGN} polydem_test_support GTest::gtest_main polydem_warnings)
  gtest_discover_tests(test_${module} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

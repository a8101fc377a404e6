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

# polydem_mpi_test(SOURCE LIBS ...): one gtest executable SOURCE from tests/mpi/SOURCE.cpp plus the
# shared MPI main (tests/mpi/mpi_main.cpp), run by mpiexec at np = 1, 2, 3, 4 as ctest tests
# SOURCE_np1 ... SOURCE_np4, label mpi (DESIGN.md §7). --oversubscribe: CI machines have few cores.
function(polydem_mpi_test source)
  if(NOT TARGET polydem_mpi_main)
    add_library(polydem_mpi_main STATIC ${PROJECT_SOURCE_DIR}/tests/mpi/mpi_main.cpp)
    target_link_libraries(polydem_mpi_main PUBLIC polydem::parallel GTest::gtest PRIVATE polydem_warnings)
  endif()
  add_executable(${source} ${CMAKE_CURRENT_SOURCE_DIR}/${source}.cpp)
  target_link_libraries(${source} PRIVATE ${ARGN} polydem_mpi_main polydem_warnings)
  foreach(np RANGE 1 4)
    add_test(NAME ${source}_np${np}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe ${MPIEXEC_PREFLAGS}
                     $<TARGET_FILE:${source}> ${MPIEXEC_POSTFLAGS})
    set_tests_properties(${source}_np${np} PROPERTIES LABELS mpi TIMEOUT 120 PROCESSORS ${np})
  endforeach()
endfunction()

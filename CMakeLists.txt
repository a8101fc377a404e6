cmake_minimum_required(VERSION 3.25)
project(polydem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Link-time optimisation in optimised builds: the narrow phase's small routines inline across
# files (measured: touching pairs 1.05 -> 0.84 µs, docs/performance.md). FP semantics unchanged.
include(CheckIPOSupported)
check_ipo_supported(RESULT POLYDEM_IPO OUTPUT ipo_message LANGUAGES CXX)
if(POLYDEM_IPO AND CMAKE_BUILD_TYPE MATCHES "Release|RelWithDebInfo")
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/tools/cmake)

option(POLYDEM_WITH_CUDA "Offload the narrow phase to CUDA (not used yet)" OFF)
option(POLYDEM_WERROR "Treat warnings as errors (CI)" OFF)
option(POLYDEM_BUILD_TESTS "Build the test suite and benchmarks" ON)

include(PolydemWarnings)
include(PolydemDependencies)
include(PolydemVersion)
include(PolydemModule)

add_subdirectory(src)
if(POLYDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Google Benchmark drivers (not run by ctest: speed is measured, not asserted).
add_executable(bench_narrowphase bench_narrowphase.cpp)
target_link_libraries(bench_narrowphase PRIVATE polydem::bench benchmark::benchmark polydem_warnings)

# Google Benchmark programs (Debian's libbenchmark-dev). Built with the project,
# never run by ctest: run benchmarks/run_all.sh, which writes results/*.csv.
find_package(benchmark REQUIRED)

foreach(name bench_potential bench_optimizer bench_simulator bench_adaptive)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE hyperspring_private benchmark::benchmark)
  hyperspring_warnings(${name})
endforeach()

# Not a benchmark: prints a hash of the bits of many optimiser results, so that a
# change to the core can be checked to leave every result bit-identical.
add_executable(result_fingerprint result_fingerprint.cpp)
target_link_libraries(result_fingerprint PRIVATE hyperspring_private)
hyperspring_warnings(result_fingerprint)

# Not a Google Benchmark: the mover tracker's cost per step (median, p99).
add_executable(bench_mover_tracker bench_mover_tracker.cpp)
target_link_libraries(bench_mover_tracker PRIVATE hyperspring_private)
hyperspring_warnings(bench_mover_tracker)

# Not a benchmark either: the timer that ab_compare.sh builds per revision (built
# here too so that it keeps compiling).
add_executable(optimize_timer optimize_timer.cpp)
target_link_libraries(optimize_timer PRIVATE hyperspring_private)
hyperspring_warnings(optimize_timer)

# Not a benchmark either: the laser cast's index against Box2D's tree walk on the shipped scenes
# (time per beam, and that every answer is the same).
add_executable(laser_cast_timer laser_cast_timer.cpp)
target_link_libraries(laser_cast_timer PRIVATE hyperspring_private hyperspring_io)
hyperspring_warnings(laser_cast_timer)

# The pinned determinism test: result_fingerprint's last line against its golden value in
# tests/golden/fingerprints.txt. The value is pinned for the Release build without
# sanitizers (another optimisation level or instrumentation may round differently).
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT HYPERSPRING_SANITIZE)
  add_test(NAME PinnedResultFingerprint
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:result_fingerprint>
                   -DGOLDEN=${PROJECT_SOURCE_DIR}/tests/golden/fingerprints.txt -DKEY=result_fingerprint
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_fingerprint.cmake)
else()
  add_test(NAME PinnedResultFingerprint
           COMMAND ${CMAKE_COMMAND} -E echo
                   "SKIPPED: the golden fingerprint is pinned for the Release build without sanitizers")
  set_tests_properties(PinnedResultFingerprint PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()

find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE HYPERSPRING_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# Toy plug-ins registered from the test tree (the exercise table of docs/architecture.md).
file(GLOB HYPERSPRING_TEST_PLUGINS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/toy_*.cpp)
add_executable(hyperspring_tests ${HYPERSPRING_TEST_SOURCES} ${HYPERSPRING_TEST_PLUGINS})
target_link_libraries(hyperspring_tests PRIVATE hyperspring_private hyperspring_io GTest::gtest GTest::gtest_main GTest::gmock)
hyperspring_warnings(hyperspring_tests)
# Tests find shared data through compile-time paths, never the working directory.
target_compile_definitions(hyperspring_tests PRIVATE
  HYPERSPRING_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HYPERSPRING_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
if(HYPERSPRING_WITH_OMPL)
  # The SE(2) planner plug-in needs OMPL's headers, as a user's planner would.
  target_sources(hyperspring_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/plugins/ompl/toy_se2_planner.cpp)
  target_link_libraries(hyperspring_tests PRIVATE hyperspring::ompl)
  target_compile_definitions(hyperspring_tests PRIVATE HYPERSPRING_TEST_OMPL_PLUGIN=1)
endif()
gtest_discover_tests(hyperspring_tests DISCOVERY_TIMEOUT 60)
target_include_directories(hyperspring_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The installed method headers compile alone: no src/ on this target's include path.
add_library(hyperspring_public_headers_alone OBJECT public_headers_alone.cpp)
target_include_directories(hyperspring_public_headers_alone PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(hyperspring_public_headers_alone PRIVATE Eigen3::Eigen)
target_compile_features(hyperspring_public_headers_alone PRIVATE cxx_std_17)
hyperspring_warnings(hyperspring_public_headers_alone)

# The pinned determinism test needs result_fingerprint (benchmarks/CMakeLists.txt).
if(NOT HYPERSPRING_BUILD_BENCHMARKS)
  add_test(NAME PinnedResultFingerprint
           COMMAND ${CMAKE_COMMAND} -E echo
                   "SKIPPED: result_fingerprint is not built (HYPERSPRING_BUILD_BENCHMARKS=OFF)")
  set_tests_properties(PinnedResultFingerprint PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()

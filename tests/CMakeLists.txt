# Unit and verification tests (tests/<layer>/*_test.cpp) run in every CI pass; long physics runs
# (*_slowtest.cpp) carry the label "slow" and are skipped under the sanitizers.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB_RECURSE SLOW_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_slowtest.cpp)
file(GLOB SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
foreach(kind unit slow)
  if(kind STREQUAL "unit")
    set(srcs ${UNIT_TESTS})
  else()
    set(srcs ${SLOW_TESTS})
  endif()
  if(NOT srcs)
    continue()
  endif()
  add_executable(shaker_${kind}_tests ${srcs} ${SUPPORT})
  target_include_directories(shaker_${kind}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(shaker_${kind}_tests PRIVATE shaker_app GTest::gtest_main)
  target_compile_definitions(shaker_${kind}_tests PRIVATE
    SHAKER_EXE="$<TARGET_FILE:shaker>" SHAKER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(shaker_${kind}_tests shaker)
  gtest_discover_tests(shaker_${kind}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${kind})
endforeach()

# Google Benchmark of the native kernels (not a test; see tests/bench/native_kernels_bench.cpp).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(shaker_kernel_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/native_kernels_bench.cpp ${SUPPORT})
  target_include_directories(shaker_kernel_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(shaker_kernel_bench PRIVATE shaker_app benchmark::benchmark)
  target_compile_definitions(shaker_kernel_bench PRIVATE
    SHAKER_EXE="$<TARGET_FILE:shaker>" SHAKER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # The Box2D adapter against the bare world it steps (tests/bench/box2d_adapter_bench.cpp).
  add_executable(shaker_box2d_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/box2d_adapter_bench.cpp ${SUPPORT})
  target_include_directories(shaker_box2d_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(shaker_box2d_bench PRIVATE shaker_app benchmark::benchmark)
  target_compile_definitions(shaker_box2d_bench PRIVATE
    SHAKER_EXE="$<TARGET_FILE:shaker>" SHAKER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
else()
  message(STATUS "Google Benchmark not found: shaker_kernel_bench is not built (apt-get install libbenchmark-dev)")
endif()

# The quick tier of every experiment (2 measured cycles per point) and its report: the whole chain
# from the suite (experiments/suite.json) to the report, without verdicts (label slow: not run under
# the sanitizers).
add_test(NAME QuickTier.EveryExperimentRunsAndReports
         COMMAND bash -c "rm -rf ${CMAKE_BINARY_DIR}/quick-tier && '$<TARGET_FILE:shaker>' run '${CMAKE_SOURCE_DIR}/experiments/suite.json' --tier quick --out ${CMAKE_BINARY_DIR}/quick-tier \
                          && test -s quick-tier/timings.tsv \
                          && test -s quick-tier/report/report.html \
                          && ! grep -E '[*][*](reproduced|not reproduced)[*][*]' quick-tier/report/report.md"
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(QuickTier.EveryExperimentRunsAndReports PROPERTIES
                     LABELS slow TIMEOUT 1200 REQUIRED_FILES $<TARGET_FILE:shaker>)

# The reliability check (scripts/reliability_check.sh): every attack on the binary (bad specs,
# --set, sweep ids, --out, a full disk, a read-only directory, signals, resume, concurrent shards,
# determinism) ends as it must, with nothing partial left. It runs on a copy of the binary in a
# mode-0700 directory, as a checkout under /root is, so that no attack depends on where the checkout
# lies or on the permissions above it.
add_test(NAME ReliabilityCheck.EveryAttackEndsCleanly
         COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/reliability_check.sh --private-copy $<TARGET_FILE:shaker>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(ReliabilityCheck.EveryAttackEndsCleanly PROPERTIES LABELS unit TIMEOUT 600 REQUIRED_FILES $<TARGET_FILE:shaker>)

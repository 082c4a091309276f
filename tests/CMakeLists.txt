find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB EVOPROG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
if(NOT (EVOPROG_PAGMO AND Pagmo_FOUND))
  list(FILTER EVOPROG_TEST_SOURCES EXCLUDE REGEX "/test_pagmo_[^/]*\\.cpp$")
endif()
if(NOT EVOPROG_HAVE_OMPL)
  list(FILTER EVOPROG_TEST_SOURCES EXCLUDE REGEX "/test_ompl_[^/]*\\.cpp$")
endif()
add_executable(evoprog_tests ${EVOPROG_TEST_SOURCES})
target_link_libraries(evoprog_tests PRIVATE evoprog evoprog_warnings GTest::gtest_main fmt::fmt)
target_compile_definitions(evoprog_tests PRIVATE
  EVOPROG_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  EVOPROG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EVOPROG_CLI="$<TARGET_FILE:evoprog_cli>")
gtest_discover_tests(evoprog_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
# 10 000 random genomes (ctest -L fuzz); the default tier runs 200 of them.
add_test(NAME fuzz.genomes10k COMMAND evoprog_tests --gtest_filter=GenomeFuzz.*)
set_tests_properties(fuzz.genomes10k PROPERTIES LABELS fuzz ENVIRONMENT EVOPROG_FUZZ_GENOMES=10000 TIMEOUT 7200)

# Slow statistical tests: ctest -L statistical. Their evolutions have a
# wall-time budget (and use every core), so they run one at a time even under
# ctest -j: two at once on 2 cores halve each one's generations and fail
# (measured 2026-12-20: 2 of 4 failed under -j2, all 4 pass alone).
file(GLOB EVOPROG_STAT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/statistical/*.cpp)
if(EVOPROG_STAT_SOURCES)
  add_executable(evoprog_stat_tests ${EVOPROG_STAT_SOURCES})
  target_link_libraries(evoprog_stat_tests PRIVATE evoprog evoprog_warnings GTest::gtest_main fmt::fmt)
  gtest_discover_tests(evoprog_stat_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS statistical RUN_SERIAL TRUE)
endif()

# End-to-end checks of the CLI: $1 the CLI, $2 the repository's data/, $3 the
# independent plan checker, which is not part of the repository: it sits beside
# it on the development machine (../shared/tools/check_plan.py). A script that
# needs the checker exits 77 without it, which ctest reports as skipped.
set(EVOPROG_CHECKER "${PROJECT_SOURCE_DIR}/../shared/tools/check_plan.py" CACHE FILEPATH
    "The independent plan checker used by the CLI tests when it exists")
file(GLOB EVOPROG_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(t ${EVOPROG_CLI_TESTS})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME cli.${n} COMMAND bash ${t} $<TARGET_FILE:evoprog_cli> ${PROJECT_SOURCE_DIR}/data ${EVOPROG_CHECKER})
  set_tests_properties(cli.${n} PROPERTIES LABELS "cli" TIMEOUT 1800 SKIP_RETURN_CODE 77)
endforeach()

# A plain clone works: clones the committed repository into an empty folder and
# runs the README's test command there (scripts/check-plain-clone.sh). A full
# second build and test run, so not in the default run: ctest -L plainclone
# (.ci/run runs it after the main tests).
add_test(NAME plainclone COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-plain-clone.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(plainclone PROPERTIES LABELS plainclone TIMEOUT 3600)

# The installed package: cmake --install into a temporary prefix, then
# examples/consumer built against it with find_package(evoprog).
add_test(NAME install.consumer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 600)

# The layers read top-down (scripts/check-layers.sh).
add_test(NAME lint.layers COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-layers.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(lint.layers PROPERTIES LABELS lint)

# Fuzzed readers (docs/robustness.md). The replay of the seed corpus runs in the
# default tier with any compiler; the libFuzzer targets need clang and
# -DEVOPROG_FUZZ=ON, and run under the fuzz label for a bounded time.
add_subdirectory(fuzz)
add_subdirectory(codepaths)

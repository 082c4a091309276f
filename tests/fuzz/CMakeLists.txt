# Fuzzed readers (docs/robustness.md): one entry point per reader in targets.cpp,
# replayed over the corpus in the default run, fuzzed with libFuzzer under clang.
set(EVOPROG_FUZZ_TARGETS scenario ascii_grid geotiff planner_file rates_file plan checkpoint genome)
set(EVOPROG_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

add_executable(evoprog_fuzz_replay replay.cpp targets.cpp)
target_link_libraries(evoprog_fuzz_replay PRIVATE evoprog evoprog_warnings)
target_compile_definitions(evoprog_fuzz_replay PRIVATE EVOPROG_FUZZ_DEM_DIR="${EVOPROG_FUZZ_CORPUS}/dem")
foreach(t ${EVOPROG_FUZZ_TARGETS})
  add_test(NAME fuzz_replay.${t} COMMAND evoprog_fuzz_replay ${t} ${EVOPROG_FUZZ_CORPUS}/${t})
  set_tests_properties(fuzz_replay.${t} PROPERTIES LABELS unit TIMEOUT 300)
endforeach()

set(EVOPROG_FUZZ_SECONDS 60 CACHE STRING "Seconds each libFuzzer target runs under ctest -L fuzz")
if(EVOPROG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "EVOPROG_FUZZ needs clang (configure with CC=clang CXX=clang++)")
  endif()
  foreach(t ${EVOPROG_FUZZ_TARGETS})
    add_executable(fuzz_${t} fuzz_main.cpp targets.cpp)
    target_link_libraries(fuzz_${t} PRIVATE evoprog evoprog_warnings)
    target_compile_definitions(fuzz_${t} PRIVATE EVOPROG_FUZZ_TARGET="${t}"
                                                 EVOPROG_FUZZ_DEM_DIR="${EVOPROG_FUZZ_CORPUS}/dem")
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    # New inputs go to a scratch corpus in the build folder; the repository's stays as committed.
    add_test(NAME fuzz.${t}
             COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
                     $<TARGET_FILE:fuzz_${t}> -max_total_time=${EVOPROG_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash-${t}- ${CMAKE_CURRENT_BINARY_DIR}/corpus-${t}
                     ${EVOPROG_FUZZ_CORPUS}/${t})
    set_tests_properties(fuzz.${t} PROPERTIES LABELS fuzz TIMEOUT 3600)
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus-${t})
  endforeach()
endif()

find_package(benchmark REQUIRED)
file(GLOB EVOPROG_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(evoprog_bench ${EVOPROG_BENCH_SOURCES})
target_link_libraries(evoprog_bench PRIVATE evoprog benchmark::benchmark)
# bench_wall_model.cpp reads the paper's maps from data/paper.
target_compile_definitions(evoprog_bench PRIVATE EVOPROG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(evoprog_bench PRIVATE fmt::fmt)

# The rows that the rates of model time are fitted to (docs/speed.md).
add_executable(evoprog_model_rows ${CMAKE_CURRENT_SOURCE_DIR}/tools/model_rows.cpp)
target_link_libraries(evoprog_model_rows PRIVATE evoprog fmt::fmt)
target_compile_definitions(evoprog_model_rows PRIVATE EVOPROG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The operators' work per individual, slot by slot (docs/speed.md).
add_executable(evoprog_operator_rates ${CMAKE_CURRENT_SOURCE_DIR}/tools/operator_rates.cpp)
target_link_libraries(evoprog_operator_rates PRIVATE evoprog fmt::fmt)
# One evaluation's wall time against its model time, map by map (docs/speed.md).
add_executable(evoprog_eval_rates ${CMAKE_CURRENT_SOURCE_DIR}/tools/eval_rates.cpp)
target_link_libraries(evoprog_eval_rates PRIVATE evoprog fmt::fmt evoprog_warnings)
target_compile_definitions(evoprog_eval_rates PRIVATE EVOPROG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# One evaluation's wall time against its model time, smoother by smoother and
# layout by layout (docs/speed.md).
add_executable(evoprog_layout_rates ${CMAKE_CURRENT_SOURCE_DIR}/tools/layout_rates.cpp)
target_link_libraries(evoprog_layout_rates PRIVATE evoprog fmt::fmt evoprog_warnings)
target_compile_definitions(evoprog_layout_rates PRIVATE EVOPROG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

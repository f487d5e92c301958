# The numeric stage (issue 3): docs/realize.md, "Performance".
add_executable(realize_benchmark ${CMAKE_CURRENT_LIST_DIR}/realize_benchmark.cc)
target_link_libraries(realize_benchmark PRIVATE mtmr_realize benchmark::benchmark_main)

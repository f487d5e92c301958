# The numeric stage (issue 3): docs/realize.md, "Performance".
add_executable(realize_benchmark ${CMAKE_CURRENT_LIST_DIR}/realize_benchmark.cc)
target_include_directories(realize_benchmark PRIVATE ${PROJECT_SOURCE_DIR})  # realize/planted.h
target_link_libraries(realize_benchmark PRIVATE mtmr_realize benchmark::benchmark_main)

# The planted-feasible run (docs/realize.md, "Planted-feasible scenarios").
# (Defined by tests/realize_tests.cmake when the tests are built.)
if(NOT TARGET realize_planted)
  add_executable(realize_planted ${CMAKE_CURRENT_LIST_DIR}/realize_planted.cc)
  target_include_directories(realize_planted PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(realize_planted PRIVATE mtmr_realize)
endif()

# The geometric certificates' cost (docs/realize.md, "Geometric certificates").
add_executable(realize_proofs_benchmark ${CMAKE_CURRENT_LIST_DIR}/realize_proofs_benchmark.cc)
target_include_directories(realize_proofs_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(realize_proofs_benchmark PRIVATE mtmr_realize mtmr_geometry
  benchmark::benchmark_main)

# Warm starts over planted scenarios (docs/performance.md, "Warm starts").
add_executable(realize_warm ${CMAKE_CURRENT_LIST_DIR}/realize_warm.cc)
target_include_directories(realize_warm PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(realize_warm PRIVATE mtmr_realize)

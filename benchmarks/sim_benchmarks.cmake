# Simulation benchmarks (issue 6): one tick of the convoy scenario.
if(TARGET mtmr_sim)
  add_executable(sim_benchmark sim_benchmark.cc)
  target_link_libraries(sim_benchmark PRIVATE mtmr_sim benchmark::benchmark)
  target_compile_definitions(sim_benchmark PRIVATE MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

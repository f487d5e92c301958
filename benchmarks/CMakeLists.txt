add_executable(check_benchmark check_benchmark.cc)
target_link_libraries(check_benchmark PRIVATE mtmr_core benchmark::benchmark_main)
target_compile_definitions(check_benchmark PRIVATE MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Each module registers its benchmarks in benchmarks/<module>_benchmarks.cmake.
file(GLOB MTMR_MODULE_BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_benchmarks.cmake)
foreach(module_benchmarks ${MTMR_MODULE_BENCHMARKS})
  include(${module_benchmarks})
endforeach()

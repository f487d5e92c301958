# Fuzz targets (issue 5, docs/robustness.md).  Always: fuzz_check_replay and
# fuzz_realize_replay, which run the fuzz entry points over fuzz/corpus/<name>
# as CTest tests.  With clang and -DMTMR_FUZZ=ON also the libFuzzer binaries
# fuzz_check and fuzz_realize (.ci/fuzz.sh).
option(MTMR_FUZZ "Build the libFuzzer targets (clang only)" OFF)

set(MTMR_FUZZ_TARGETS check)
if(TARGET mtmr_realize)
  list(APPEND MTMR_FUZZ_TARGETS realize)
endif()

if(MTMR_BUILD_TESTS)
  enable_testing()
endif()
foreach(name ${MTMR_FUZZ_TARGETS})
  set(library mtmr_core)
  if(name STREQUAL "realize")
    set(library mtmr_realize)
  endif()
  add_executable(fuzz_${name}_replay ${name}_fuzzer.cc replay_main.cc)
  target_link_libraries(fuzz_${name}_replay PRIVATE ${library})
  if(MTMR_BUILD_TESTS)
    add_test(NAME fuzz_${name}_corpus
             COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz_${name}_corpus PROPERTIES TIMEOUT 300)
  endif()
  if(MTMR_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_executable(fuzz_${name} ${name}_fuzzer.cc)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${name} PRIVATE ${library})
  endif()
endforeach()

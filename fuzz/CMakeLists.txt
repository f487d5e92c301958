# Fuzz targets (issue 5, docs/robustness.md).  Always: fuzz_<name>_replay,
# which runs the fuzz entry point over fuzz/corpus/<name> as a CTest test
# (fuzz_lmcp_replay also over the OpenAMASE capture of ../shared/lmcp when it
# is there).  With clang and -DMTMR_FUZZ=ON also the libFuzzer binaries
# fuzz_<name> (.ci/fuzz.sh).  Targets: check (scenario loader + checkers),
# realize (the numeric stage), lmcp (the bridge's socket input: frame reader
# and LMCP decoder).
option(MTMR_FUZZ "Build the libFuzzer targets (clang only)" OFF)

set(MTMR_FUZZ_TARGETS check)
if(TARGET mtmr_realize)
  list(APPEND MTMR_FUZZ_TARGETS realize)
endif()
if(TARGET mtmr_lmcp)
  list(APPEND MTMR_FUZZ_TARGETS lmcp)
endif()
set(MTMR_LMCP_SHARED_CAPTURE ${PROJECT_SOURCE_DIR}/../shared/lmcp)

if(MTMR_BUILD_TESTS)
  enable_testing()
endif()
foreach(name ${MTMR_FUZZ_TARGETS})
  set(library mtmr_core)
  if(name STREQUAL "realize")
    set(library mtmr_realize)
  elseif(name STREQUAL "lmcp")
    set(library mtmr_lmcp)
  endif()
  add_executable(fuzz_${name}_replay ${name}_fuzzer.cc replay_main.cc)
  target_link_libraries(fuzz_${name}_replay PRIVATE ${library})
  if(MTMR_BUILD_TESTS)
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(name STREQUAL "lmcp")
      foreach(capture amase-TeamSearches-20s.bin mission-command-vehicle1.bin)
        if(EXISTS ${MTMR_LMCP_SHARED_CAPTURE}/${capture})
          list(APPEND inputs ${MTMR_LMCP_SHARED_CAPTURE}/${capture})
        endif()
      endforeach()
    endif()
    add_test(NAME fuzz_${name}_corpus COMMAND fuzz_${name}_replay ${inputs})
    set_tests_properties(fuzz_${name}_corpus PROPERTIES TIMEOUT 300)
  endif()
  if(MTMR_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_executable(fuzz_${name} ${name}_fuzzer.cc)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${name} PRIVATE ${library})
  endif()
endforeach()

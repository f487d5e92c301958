# Property-based cross-validation (issue 5, docs/validation.md).  CTest runs a
# bounded number of cases per property (MTMR_PROPERTY_CASES); the long run is
#   RC_PARAMS="max_success=20000" build/tests/property_test   (a fresh random seed)
# and a failure is replayed with the RC_PARAMS="reproduce=..." it prints.
if(TARGET mtmr_validation)
  find_package(rapidcheck REQUIRED)
  set(MTMR_PROPERTY_CASES 3000 CACHE STRING "RapidCheck cases per property under CTest")
  # (MTMR_PROPERTY_SEED: tests/CMakeLists.txt.)
  add_executable(property_test ${CMAKE_CURRENT_LIST_DIR}/property_test.cc)
  target_include_directories(property_test PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_LIST_DIR})
  target_compile_definitions(property_test PRIVATE MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(property_test PRIVATE
    mtmr_validation rapidcheck rapidcheck_gtest GTest::gtest_main)
  # GraphVerdictIgnoresOrderOfTasksConstraintsAndRules checks each setting
  # several times with the 1,754 builtin rules and the two-premise rules: at
  # 3,000 cases it was CI's slowest test (67 s), so CI gives it
  # MTMR_PROPERTY_BIG_CASES; the long run gives it MTMR_PROPERTY_LONG_CASES.
  set(MTMR_PROPERTY_BIG_CASES 1000 CACHE STRING
      "RapidCheck cases of the properties labelled big under CTest")
  if(MTMR_PROPERTY_BIG_CASES GREATER MTMR_PROPERTY_CASES)
    set(MTMR_PROPERTY_BIG_CASES ${MTMR_PROPERTY_CASES})
  endif()
  mtmr_gtest(property_test BIG "Property.GraphVerdictIgnoresOrderOfTasksConstraintsAndRules"
    PROPERTIES ENVIRONMENT "RC_PARAMS=seed=${MTMR_PROPERTY_SEED} max_success=${MTMR_PROPERTY_CASES} max_size=100"
               TIMEOUT 300
    BIG_PROPERTIES ENVIRONMENT "RC_PARAMS=seed=${MTMR_PROPERTY_SEED} max_success=${MTMR_PROPERTY_BIG_CASES} max_size=100")

  # (The command's objects are apps/'s: mtmr_cli_crossval, mtmr_cli_commands.)
  add_executable(crossval_test ${CMAKE_CURRENT_LIST_DIR}/crossval_test.cc)
  target_include_directories(crossval_test PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_LIST_DIR})
  target_link_libraries(crossval_test PRIVATE mtmr_cli_crossval mtmr_cli_commands
    mtmr_validation CLI11::CLI11 GTest::gtest_main)
  target_compile_definitions(crossval_test PRIVATE
    MTMR_CROSSVAL_DATA="${CMAKE_CURRENT_LIST_DIR}/data/crossval"
    MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mtmr_gtest(crossval_test BIG "GraphChecker.ManyEntitiesLeaveVerdictAndGraphUnchanged")

  # The graph and exact checkers agree on fresh random settings of 1 to 6
  # robots and up to 6 tasks (the long runs, and the rare settings of 7 or
  # more robots the builtin rules still miss: docs/validation.md).
  set(MTMR_CROSSVAL_CASES 10000 CACHE STRING "settings of the crossval_agreement test")
  add_test(NAME crossval_agreement
    COMMAND $<TARGET_FILE:mtmr> crossval --cases ${MTMR_CROSSVAL_CASES}
            --seed ${MTMR_PROPERTY_SEED} --robots 1:6 --tasks 6 --no-numeric)
  set_tests_properties(crossval_agreement PROPERTIES TIMEOUT 600)

  # The long runs (label long: `MTMR_LONG=1 bash tools/test.sh`,
  # docs/validation.md "CI and the long runs"), from the same fresh seed:
  # every property with MTMR_PROPERTY_LONG_CASES cases, and the
  # cross-validation at the sizes of the issue targets: 1,000,000 settings of
  # 1 to 6 robots (two halves, seeds S and S+1, so that ctest -j2 runs them
  # side by side) and settings of 7 to 8 robots, up to 8 tasks.
  set(MTMR_PROPERTY_LONG_CASES 20000 CACHE STRING "RapidCheck cases per property in the long run")
  set(property_long_environment
    "RC_PARAMS=seed=${MTMR_PROPERTY_SEED} max_success=${MTMR_PROPERTY_LONG_CASES} max_size=100")
  if(MTMR_TEST_DISCOVERY)
    gtest_discover_tests(property_test DISCOVERY_TIMEOUT 120 TEST_FILTER "Property.*"
      TEST_SUFFIX .long
      PROPERTIES ENVIRONMENT "${property_long_environment}" TIMEOUT 3600 LABELS long)
  else()
    add_test(NAME property_test.cases.long COMMAND property_test "--gtest_filter=Property.*")
    set_tests_properties(property_test.cases.long PROPERTIES
      ENVIRONMENT "${property_long_environment}" TIMEOUT 3600 LABELS long)
  endif()
  math(EXPR mtmr_second_seed "${MTMR_PROPERTY_SEED} + 1")
  foreach(half a b)
    set(seed ${MTMR_PROPERTY_SEED})
    if(half STREQUAL "b")
      set(seed ${mtmr_second_seed})
    endif()
    add_test(NAME crossval_agreement_1m_${half}
      COMMAND $<TARGET_FILE:mtmr> crossval --cases 500000 --seed ${seed}
              --robots 1:6 --tasks 8 --no-numeric)
    set_tests_properties(crossval_agreement_1m_${half} PROPERTIES
      TIMEOUT 3600 LABELS long COST 900)
  endforeach()
  add_test(NAME crossval_agreement_78
    COMMAND $<TARGET_FILE:mtmr> crossval --cases 20000 --seed ${MTMR_PROPERTY_SEED}
            --robots 7:8 --tasks 8 --no-numeric)
  set_tests_properties(crossval_agreement_78 PROPERTIES TIMEOUT 3600 LABELS long COST 200)
endif()

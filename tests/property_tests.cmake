# Property-based cross-validation (issue 5, docs/validation.md).  CTest runs a
# bounded number of cases per property (MTMR_PROPERTY_CASES); the long run is
#   RC_PARAMS="max_success=20000" build/tests/property_test   (a fresh random seed)
# and a failure is replayed with the RC_PARAMS="reproduce=..." it prints.
if(TARGET mtmr_validation)
  find_package(rapidcheck REQUIRED)
  set(MTMR_PROPERTY_CASES 3000 CACHE STRING "RapidCheck cases per property under CTest")
  # tools/test.sh draws a fresh seed each run and prints it; a build of its
  # own keeps 1 (same inputs, same result).
  set(MTMR_PROPERTY_SEED 1 CACHE STRING "RapidCheck and crossval seed under CTest")
  add_executable(property_test ${CMAKE_CURRENT_LIST_DIR}/property_test.cc)
  target_include_directories(property_test PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_LIST_DIR})
  target_compile_definitions(property_test PRIVATE MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(property_test PRIVATE
    mtmr_validation rapidcheck rapidcheck_gtest GTest::gtest_main)
  gtest_discover_tests(property_test DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "RC_PARAMS=seed=${MTMR_PROPERTY_SEED} max_success=${MTMR_PROPERTY_CASES} max_size=100"
               TIMEOUT 300)

  add_executable(crossval_test
    ${CMAKE_CURRENT_LIST_DIR}/crossval_test.cc
    ${PROJECT_SOURCE_DIR}/apps/crossval_command.cc
    ${PROJECT_SOURCE_DIR}/apps/commands.cc)
  target_include_directories(crossval_test PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_LIST_DIR})
  target_link_libraries(crossval_test PRIVATE mtmr_validation CLI11::CLI11 GTest::gtest_main)
  target_compile_definitions(crossval_test PRIVATE
    MTMR_CROSSVAL_DATA="${CMAKE_CURRENT_LIST_DIR}/data/crossval"
    MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(crossval_test DISCOVERY_TIMEOUT 60)

  # The graph and exact checkers agree on fresh random settings of 1 to 6
  # robots and up to 6 tasks (the long runs, and the rare settings of 7 or
  # more robots the builtin rules still miss: docs/validation.md).
  set(MTMR_CROSSVAL_CASES 10000 CACHE STRING "settings of the crossval_agreement test")
  add_test(NAME crossval_agreement
    COMMAND $<TARGET_FILE:mtmr> crossval --cases ${MTMR_CROSSVAL_CASES}
            --seed ${MTMR_PROPERTY_SEED} --robots 1:6 --tasks 6 --no-numeric)
  set_tests_properties(crossval_agreement PROPERTIES TIMEOUT 600)
endif()

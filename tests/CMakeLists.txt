include(GoogleTest)
set(MTMR_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

add_executable(core_test
  check_test.cc
  domain_test.cc
  file_util_test.cc
  graph_checker_test.cc
  incremental_test.cc
  info_test.cc
  rule_derivation_test.cc
  scenario_test.cc
  symbolic_cases_test.cc)
target_link_libraries(core_test PRIVATE mtmr_core nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(core_test PRIVATE
  MTMR_TEST_DATA="${MTMR_TEST_DATA}" MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(core_test DISCOVERY_TIMEOUT 60)

add_test(NAME cli_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:mtmr> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_test PROPERTIES COST 100)

# Each module registers its tests in tests/<module>_tests.cmake.
file(GLOB MTMR_MODULE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_tests.cmake)
foreach(module_tests ${MTMR_MODULE_TESTS})
  include(${module_tests})
endforeach()

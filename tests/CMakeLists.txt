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

# The builtin basis (5 premises over 7 variables) takes about 6 minutes to
# derive (docs/domains.md): the costliest test, started first.
add_test(NAME derived_builtin_basis_test
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/derived_domain_test.sh $<TARGET_FILE:mtmr>
    ${PROJECT_SOURCE_DIR} uav.yaml --max-premises 5 --max-variables 7 --reduce)
set_tests_properties(derived_builtin_basis_test PROPERTIES COST 1000 TIMEOUT 1800)

# Each module registers its tests in tests/<module>_tests.cmake.
file(GLOB MTMR_MODULE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_tests.cmake)
foreach(module_tests ${MTMR_MODULE_TESTS})
  include(${module_tests})
endforeach()

include(GoogleTest)
set(MTMR_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
# tools/test.sh draws a fresh seed each run and prints it; a build of its
# own keeps 1 (same inputs, same result).
set(MTMR_PROPERTY_SEED 1 CACHE STRING "RapidCheck, crossval and planted-run seed under CTest")

# CTest labels (docs/validation.md, "CI and the long runs"):
#   long  a long run: not in CI (`bash tools/test.sh`), run by
#         `MTMR_LONG=1 bash tools/test.sh`; `ctest -L long` / `-LE long`.
#   big   repeats a big computation (rule derivation, large graphs, many
#         checks over the 1,754 builtin rules): in CI's release suite, but
#         not under the sanitizers (.ci/sanitizers.sh runs -LE 'long|big').
#
# mtmr_gtest(TARGET [BIG gtest-filter] [PROPERTIES ...] [BIG_PROPERTIES ...])
# registers a GoogleTest executable's tests: a suite whose name ends in
# `Long` (TEST(DomainLong, ...)) is labelled long, the tests that BIG matches
# (patterns joined by ':') big, with BIG_PROPERTIES after PROPERTIES, and the
# rest is neither.  With MTMR_TEST_DISCOVERY=ON (the default) each test is
# its own CTest test; OFF registers one CTest test per executable and label
# (TARGET, TARGET.big, TARGET.long), each one process: the sanitizer build
# uses it, where a process start (the builtin domain's 1,754 rules loaded
# unoptimised) costs seconds and discovery runs each binary at build time.
option(MTMR_TEST_DISCOVERY "One CTest test per GoogleTest test (OFF: one per executable and label)" ON)
function(mtmr_gtest target)
  cmake_parse_arguments(arg "" "BIG" "PROPERTIES;BIG_PROPERTIES" ${ARGN})
  if(arg_BIG)
    set(normal_filter "-*Long.*:${arg_BIG}")
    set(big_filter "${arg_BIG}-*Long.*")
  else()
    set(normal_filter "-*Long.*")
  endif()
  if(MTMR_TEST_DISCOVERY)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 TEST_FILTER "${normal_filter}"
      PROPERTIES ${arg_PROPERTIES})
    if(arg_BIG)
      gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 TEST_FILTER "${big_filter}"
        PROPERTIES ${arg_PROPERTIES} ${arg_BIG_PROPERTIES} LABELS big)
    endif()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 TEST_FILTER "*Long.*"
      PROPERTIES ${arg_PROPERTIES} LABELS long)
  else()
    # (One process runs many tests: a longer time limit than one test's.)
    add_test(NAME ${target} COMMAND ${target} "--gtest_filter=${normal_filter}")
    set_tests_properties(${target} PROPERTIES ${arg_PROPERTIES} TIMEOUT 1800)
    if(arg_BIG)
      add_test(NAME ${target}.big COMMAND ${target} "--gtest_filter=${big_filter}")
      set_tests_properties(${target}.big PROPERTIES ${arg_PROPERTIES} ${arg_BIG_PROPERTIES}
        TIMEOUT 3600 LABELS big)
    endif()
    add_test(NAME ${target}.long COMMAND ${target} "--gtest_filter=*Long.*")
    set_tests_properties(${target}.long PROPERTIES ${arg_PROPERTIES} TIMEOUT 3600 LABELS long)
  endif()
endfunction()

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
mtmr_gtest(core_test BIG
  "DeriveRuleBasis.EveryRuleWithinTheBoundsFollowsFromTheBasis:DeriveRuleBasis.IsTheReductionOfTheCompleteListForThreePremises:DeriveRuleBasis.OneOrientationPerPremiseStillDerivesEveryRule:DeriveRules.ThreePremisesReachNoSeventhVariable:DeriveRules.EveryRuleIsValidAndMinimal:DeriveRules.FindsAsManyRulesAsTheUnprunedEnumeration:SymbolicCases.GraphCheckerVariantsGiveTheSameVerdicts:Domain.BuiltinRuleBasisHasRulesOfUpToFivePremisesOverSevenVariables")

add_test(NAME cli_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:mtmr> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_test PROPERTIES COST 100)

# The builtin basis (5 premises over 7 variables) takes about 6 to 8 minutes
# to derive (docs/domains.md): the costliest test, started first.
add_test(NAME derived_builtin_basis_test
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/derived_domain_test.sh $<TARGET_FILE:mtmr>
    ${PROJECT_SOURCE_DIR} uav.yaml --max-premises 5 --max-variables 7 --reduce)
# A long run (label long); CI's share of the derivation is cli_test, which
# re-derives the five smaller shipped bases (uav-p4v6, uav-v7, uav-s8,
# uav-p3, uav-p2) with the same code.
set_tests_properties(derived_builtin_basis_test PROPERTIES COST 1000 TIMEOUT 1800 LABELS long)

# Each module registers its tests in tests/<module>_tests.cmake.
file(GLOB MTMR_MODULE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_tests.cmake)
foreach(module_tests ${MTMR_MODULE_TESTS})
  include(${module_tests})
endforeach()

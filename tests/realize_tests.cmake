# The numeric stage, its SVG picture and the `mtmr realize` command (issue 3).
# (The command's objects are apps/'s: mtmr_cli_realize, mtmr_cli_commands.)
add_executable(realize_test ${CMAKE_CURRENT_LIST_DIR}/realize_test.cc)
target_include_directories(realize_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(realize_test PRIVATE mtmr_cli_realize mtmr_cli_commands
  mtmr_realize mtmr_render CLI11::CLI11 nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(realize_test PRIVATE MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
mtmr_gtest(realize_test BIG "Realize.RandomStartsRealizeWhatTheFourOldStartsMiss")

# Planted-feasible scenarios and the infeasibility certificates (issue 12).
add_executable(realize_planted_test ${CMAKE_CURRENT_LIST_DIR}/realize_planted_test.cc)
target_include_directories(realize_planted_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(realize_planted_test PRIVATE mtmr_realize mtmr_geometry Ceres::ceres
  GTest::gtest_main)
mtmr_gtest(realize_planted_test)

# The documented planted run (docs/realize.md): 2,000 scenarios up to 30
# robots; fails on any proof of infeasibility.  A long run (label long).
if(NOT TARGET realize_planted)
  add_executable(realize_planted ${PROJECT_SOURCE_DIR}/benchmarks/realize_planted.cc)
  target_include_directories(realize_planted PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(realize_planted PRIVATE mtmr_realize)
endif()
# Issue 24's goals: >= 99.9 % of the 2,000 realized, and >= 99.5 % of 500
# with 31-100 robots and up to 16 obstacles (each within the default 1 s
# time budget, so a heavily loaded machine can miss more).
add_test(NAME realize_planted_2000
  COMMAND realize_planted --count 2000 --seed ${MTMR_PROPERTY_SEED} --min-realized 99.9)
set_tests_properties(realize_planted_2000 PROPERTIES TIMEOUT 3600 LABELS long COST 300)
add_test(NAME realize_planted_large_500
  COMMAND realize_planted --count 500 --seed ${MTMR_PROPERTY_SEED} --min-robots 31
          --max-robots 100 --max-obstacles 16 --min-realized 99.5)
set_tests_properties(realize_planted_large_500 PROPERTIES TIMEOUT 3600 LABELS long COST 300)

# The geometric certificates and the scenarios infeasible through geometry
# (issue 24); the run over 2,000 planted scenarios is labelled long.
add_executable(realize_geometric_test ${CMAKE_CURRENT_LIST_DIR}/realize_geometric_test.cc)
target_include_directories(realize_geometric_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(realize_geometric_test PRIVATE mtmr_realize mtmr_geometry GTest::gtest_main)
mtmr_gtest(realize_geometric_test)

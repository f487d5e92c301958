# Simulation tests (issue 6): the shipped convoy scenario, determinism, bad input.
if(TARGET mtmr_sim)
  add_executable(sim_test sim_test.cc)
  target_link_libraries(sim_test PRIVATE mtmr_sim GTest::gtest_main)
  target_compile_definitions(sim_test PRIVATE MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mtmr_gtest(sim_test)
  # Collision avoidance (issue 28 item 6, sim/avoidance.h).
  add_executable(avoidance_test avoidance_test.cc)
  target_link_libraries(avoidance_test PRIVATE mtmr_sim GTest::gtest_main)
  target_compile_definitions(avoidance_test PRIVATE MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mtmr_gtest(avoidance_test)
endif()

# `mtmr simulate --out DIR` writes DIR/summary.json (issue 14).
if(TARGET mtmr)
  add_test(NAME sim_cli_test
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/sim_cli_test.sh $<TARGET_FILE:mtmr> ${PROJECT_SOURCE_DIR})
endif()

# The controller's motion options of issue 28 (reachable plans, monitoring
# range, re-plan jumps, the offer test's starts).
if(TARGET mtmr_sim)
  add_executable(controller_test controller_test.cc)
  target_link_libraries(controller_test PRIVATE mtmr_sim GTest::gtest_main)
  target_compile_definitions(controller_test PRIVATE MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mtmr_gtest(controller_test)
endif()

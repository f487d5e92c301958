# Generated missions (issue 28, docs/missions.md): the generator, its
# plausibility check, the batch runner and the table.
#
# The batch gate: `mtmr mission run` over the missions of seeds
# MTMR_MISSION_GATE_SEED .. +MTMR_MISSION_GATE_COUNT-1 must reach these
# counts (set just below what the controller of main achieved when the gate
# was added, docs/missions.md "The CI gate"; raise them as the controller
# improves).
set(MTMR_MISSION_GATE_SEED 1)
set(MTMR_MISSION_GATE_COUNT 10)
set(MTMR_MISSION_GATE_ESCORT_HELD 9)        # missions with the escort held >= 0.90
set(MTMR_MISSION_GATE_RELAY_HELD 8)         # missions with the relay held >= 0.90
set(MTMR_MISSION_GATE_MONITORS_HELD 22)     # accepted monitoring tasks held >= 0.85
set(MTMR_MISSION_GATE_COVERAGE 0.74)        # pooled monitoring coverage
set(MTMR_MISSION_GATE_CLOSE_MISSIONS 0)     # at most this many missions closer than radii + 10 m
if(TARGET mtmr_sim)
  add_executable(mission_test mission_test.cc)
  target_link_libraries(mission_test PRIVATE mtmr_sim GTest::gtest_main)
  target_compile_definitions(mission_test PRIVATE MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mtmr_gtest(mission_test)
endif()
if(TARGET mtmr)
  add_test(NAME mission_batch_test
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/mission_batch_test.sh $<TARGET_FILE:mtmr>
                   ${MTMR_MISSION_GATE_SEED} ${MTMR_MISSION_GATE_COUNT}
                   ${MTMR_MISSION_GATE_ESCORT_HELD} ${MTMR_MISSION_GATE_RELAY_HELD}
                   ${MTMR_MISSION_GATE_MONITORS_HELD} ${MTMR_MISSION_GATE_COVERAGE}
                   ${MTMR_MISSION_GATE_CLOSE_MISSIONS})
  set_tests_properties(mission_batch_test PROPERTIES COST 50)
endif()

# The assignment rules and the paper's synthetic evaluation (issue 4).
if(TARGET mtmr_experiments)
  add_executable(experiments_test ${CMAKE_CURRENT_LIST_DIR}/experiments_test.cc)
  target_link_libraries(experiments_test PRIVATE mtmr_experiments GTest::gtest_main)
  mtmr_gtest(experiments_test)
endif()

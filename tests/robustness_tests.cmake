# Bad numeric input for `mtmr realize` (issue 5, docs/robustness.md): exit 2
# with a FILE:LINE:COL message.  The fuzz corpus replays are registered by
# fuzz/CMakeLists.txt.
if(TARGET mtmr_realize)
  add_test(NAME bad_numeric_input_test
    COMMAND ${CMAKE_CURRENT_LIST_DIR}/bad_numeric_input_test.sh $<TARGET_FILE:mtmr>)
endif()

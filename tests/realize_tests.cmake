# The numeric stage and its SVG picture (issue 3).
add_executable(realize_test ${CMAKE_CURRENT_LIST_DIR}/realize_test.cc)
target_link_libraries(realize_test PRIVATE mtmr_realize mtmr_render GTest::gtest_main)
gtest_discover_tests(realize_test DISCOVERY_TIMEOUT 60)

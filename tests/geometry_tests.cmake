add_executable(geometry_test geometry_test.cc)
target_link_libraries(geometry_test PRIVATE mtmr_geometry GTest::gtest_main)
mtmr_gtest(geometry_test)

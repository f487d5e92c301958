# The numeric stage, its SVG picture and the `mtmr realize` command (issue 3).
add_executable(realize_test
  ${CMAKE_CURRENT_LIST_DIR}/realize_test.cc
  ${PROJECT_SOURCE_DIR}/apps/realize_command.cc
  ${PROJECT_SOURCE_DIR}/apps/commands.cc)
target_include_directories(realize_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(realize_test PRIVATE
  mtmr_realize mtmr_render CLI11::CLI11 nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(realize_test PRIVATE MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(realize_test DISCOVERY_TIMEOUT 60)

# Planted-feasible scenarios and the infeasibility certificates (issue 12).
add_executable(realize_planted_test ${CMAKE_CURRENT_LIST_DIR}/realize_planted_test.cc)
target_include_directories(realize_planted_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(realize_planted_test PRIVATE mtmr_realize mtmr_geometry Ceres::ceres
  GTest::gtest_main)
gtest_discover_tests(realize_planted_test DISCOVERY_TIMEOUT 60)

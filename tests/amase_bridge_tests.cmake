# The OpenAMASE bridge (amase/bridge.h, `mtmr amase run`, issue 7): loopback
# servers play AMASE.  The capture-based tests need the OpenAMASE reference
# data in ../shared/lmcp next to the source tree and skip themselves without it.
if(TARGET mtmr_amase)
  find_package(Threads REQUIRED)
  add_executable(amase_bridge_test ${CMAKE_CURRENT_LIST_DIR}/amase_bridge_test.cc)
  target_link_libraries(amase_bridge_test PRIVATE
    mtmr_amase nlohmann_json::nlohmann_json Threads::Threads GTest::gtest_main)
  # The command-line tests run the mtmr binary.
  add_dependencies(amase_bridge_test mtmr)
  target_compile_definitions(amase_bridge_test PRIVATE
    MTMR_LMCP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared/lmcp"
    MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MTMR_BINARY="$<TARGET_FILE:mtmr>")
  mtmr_gtest(amase_bridge_test)
endif()

# The AMASE scenario export (amase/export.h), read back with the LMCP XML reader.
if(TARGET mtmr_amase)
  add_executable(amase_export_test ${CMAKE_CURRENT_LIST_DIR}/amase_export_test.cc)
  target_link_libraries(amase_export_test PRIVATE mtmr_amase GTest::gtest_main)
  target_compile_definitions(amase_export_test PRIVATE
    MTMR_LMCP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared/lmcp")
  mtmr_gtest(amase_export_test)
endif()

# Velocities from successive positions (sim/velocity.h, issue 28) on the
# recorded OpenAMASE traffic of ../shared/lmcp and the exported convoy routes.
if(TARGET mtmr_amase)
  add_executable(amase_velocity_test ${CMAKE_CURRENT_LIST_DIR}/amase_velocity_test.cc)
  target_link_libraries(amase_velocity_test PRIVATE mtmr_amase GTest::gtest_main)
  target_compile_definitions(amase_velocity_test PRIVATE
    MTMR_LMCP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared/lmcp"
    MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mtmr_gtest(amase_velocity_test)
endif()

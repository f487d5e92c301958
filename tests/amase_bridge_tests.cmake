# The OpenAMASE bridge (lmcp/bridge.h, `mtmr amase run`, issue 7): loopback
# servers play AMASE.  The capture-based tests need the OpenAMASE reference
# data in ../shared/lmcp next to the source tree and skip themselves without it.
if(TARGET mtmr_sim AND TARGET mtmr_lmcp)
  find_package(Threads REQUIRED)
  add_executable(amase_bridge_test ${CMAKE_CURRENT_LIST_DIR}/amase_bridge_test.cc)
  target_link_libraries(amase_bridge_test PRIVATE
    mtmr_lmcp mtmr_sim nlohmann_json::nlohmann_json Threads::Threads GTest::gtest_main)
  # The command-line tests run the mtmr binary.
  add_dependencies(amase_bridge_test mtmr)
  target_compile_definitions(amase_bridge_test PRIVATE
    MTMR_LMCP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared/lmcp"
    MTMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MTMR_BINARY="$<TARGET_FILE:mtmr>")
  gtest_discover_tests(amase_bridge_test DISCOVERY_TIMEOUT 60)
endif()

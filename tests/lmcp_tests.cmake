# The LMCP codec, framing, TCP helper and AMASE export (issue 7).  Tests that
# need the OpenAMASE reference data find it in ../shared/lmcp next to the
# source tree and skip themselves when it is absent.
if(TARGET mtmr_lmcp)
  find_package(Threads REQUIRED)
  add_executable(lmcp_test ${CMAKE_CURRENT_LIST_DIR}/lmcp_test.cc)
  target_link_libraries(lmcp_test PRIVATE mtmr_lmcp Threads::Threads GTest::gtest_main)
  target_compile_definitions(lmcp_test PRIVATE
    MTMR_LMCP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared/lmcp")
  mtmr_gtest(lmcp_test)
endif()

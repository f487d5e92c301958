# OpenAMASE: the scenario export (`mtmr amase export`) and the bridge that
# drives AMASE with the simulation's controller (`mtmr amase run`), over the
# LMCP codec in lmcp/.
if(TARGET mtmr_sim AND TARGET mtmr_lmcp)
  add_library(mtmr_amase STATIC
    bridge.cc
    export.cc)
  target_include_directories(mtmr_amase PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(mtmr_amase PUBLIC mtmr_lmcp mtmr_sim PRIVATE nlohmann_json::nlohmann_json)
endif()

# LMCP / CMASI codec, framing, TCP and the AMASE scenario export (issue 7).
add_library(mtmr_lmcp STATIC
  amase_export.cc
  cmasi.cc
  codec.cc
  frame_reader.cc
  object.cc
  schema.cc
  tcp.cc
  xml.cc)
target_include_directories(mtmr_lmcp PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(mtmr_lmcp PUBLIC mtmr_core)

# The bridge (lmcp/bridge.h, `mtmr amase run`) drives AMASE with the
# simulation's controller, so it needs mtmr_sim.
if(TARGET mtmr_sim)
  target_sources(mtmr_lmcp PRIVATE bridge.cc)
  target_link_libraries(mtmr_lmcp PUBLIC mtmr_sim)
endif()

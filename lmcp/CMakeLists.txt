# LMCP / CMASI: the message codec, XML schema reading, framing and TCP.
# The OpenAMASE export and bridge that use it live in amase/.
add_library(mtmr_lmcp STATIC
  cmasi.cc
  codec.cc
  frame_reader.cc
  object.cc
  schema.cc
  tcp.cc
  xml.cc)
target_include_directories(mtmr_lmcp PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(mtmr_lmcp PUBLIC mtmr_core)

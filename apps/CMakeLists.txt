# The mtmr command-line tool.  Every apps/*_command.cc registers one
# subcommand (apps/commands.h); the libraries they need are linked when built.
file(GLOB MTMR_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cc)
add_executable(mtmr mtmr.cc commands.cc ${MTMR_COMMAND_SOURCES})
target_link_libraries(mtmr PRIVATE mtmr_core CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(library mtmr_realize mtmr_render mtmr_experiments mtmr_sim mtmr_lmcp mtmr_amase mtmr_validation)
  if(TARGET ${library})
    target_link_libraries(mtmr PRIVATE ${library})
  endif()
endforeach()
install(TARGETS mtmr)

# The mtmr command-line tool.  Every apps/*_command.cc registers one
# subcommand (apps/commands.h).
#
# Each source is compiled once, into an object library mtmr_cli_<name>
# (mtmr_cli_commands for commands.cc) that links what the subcommand needs.
# The binary links them all, and so do the tests that drive a subcommand
# in-process (realize_test, crossval_test): tests never recompile the
# command sources, and a test build needs only the libraries its commands use.
set(MTMR_CLI_NEEDS_amase mtmr_amase mtmr_sim)
set(MTMR_CLI_NEEDS_assign mtmr_realize)
set(MTMR_CLI_NEEDS_amase_run mtmr_amase mtmr_sim)
set(MTMR_CLI_NEEDS_crossval mtmr_validation)
set(MTMR_CLI_NEEDS_experiment mtmr_experiments)
set(MTMR_CLI_NEEDS_mission mtmr_sim)
set(MTMR_CLI_NEEDS_realize mtmr_realize mtmr_render)
set(MTMR_CLI_NEEDS_simulate mtmr_sim)

add_library(mtmr_cli_commands OBJECT commands.cc)
target_link_libraries(mtmr_cli_commands PUBLIC mtmr_core CLI11::CLI11)
add_executable(mtmr mtmr.cc)
# `mtmr --version` and mtmr.__version__ (python/) both come from project(VERSION).
target_compile_definitions(mtmr PRIVATE MTMR_VERSION="${PROJECT_VERSION}")
target_link_libraries(mtmr PRIVATE mtmr_cli_commands mtmr_core CLI11::CLI11
  nlohmann_json::nlohmann_json)
file(GLOB MTMR_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cc)
foreach(source ${MTMR_COMMAND_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_command$" "" name ${name})
  if(NOT DEFINED MTMR_CLI_NEEDS_${name})
    message(FATAL_ERROR "apps/${name}_command.cc: list the libraries it needs in MTMR_CLI_NEEDS_${name}")
  endif()
  set(available TRUE)
  foreach(library ${MTMR_CLI_NEEDS_${name}})
    if(NOT TARGET ${library})
      set(available FALSE)
    endif()
  endforeach()
  if(available)
    add_library(mtmr_cli_${name} OBJECT ${source})
    target_link_libraries(mtmr_cli_${name} PUBLIC mtmr_core CLI11::CLI11
      nlohmann_json::nlohmann_json ${MTMR_CLI_NEEDS_${name}})
    target_link_libraries(mtmr PRIVATE mtmr_cli_${name})
  endif()
endforeach()
install(TARGETS mtmr)

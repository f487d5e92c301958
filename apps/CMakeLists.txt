add_executable(mtmr mtmr.cc commands.cc)
target_link_libraries(mtmr PRIVATE mtmr_core CLI11::CLI11)
install(TARGETS mtmr)

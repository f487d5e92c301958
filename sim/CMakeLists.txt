# mtmr_sim: the convoy simulation (issue 6, docs/simulation.md): the file
# format, the kinematic world, the controller (tasks, assignment, realize,
# goals, orbits, collision avoidance), the log and the pictures; the mission
# generator and the batch runner (mission.cc, batch.cc, docs/missions.md).
find_package(Threads REQUIRED)
add_library(mtmr_sim STATIC config.cc world.cc controller.cc orbit.cc avoidance.cc simulation.cc outputs.cc
  velocity.cc mission.cc batch.cc)
target_include_directories(mtmr_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(mtmr_sim
  PUBLIC mtmr_realize mtmr_core
  PRIVATE mtmr_geometry yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(mtmr_sim PRIVATE
  MTMR_SIM_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_margins.py")

# The symbolic core: information model, rules, closure, both checkers,
# scenario files.  No Ceres here; CGAL only through geometry/ (polygon checks).
file(READ ${PROJECT_SOURCE_DIR}/data/domains/uav.yaml MTMR_UAV_DOMAIN_YAML)
configure_file(builtin_domains.cc.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_domains.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/data/domains/uav.yaml)

add_library(mtmr_core STATIC
  check.cc
  dense_rational.cc
  domain.cc
  error.cc
  exact_checker.cc
  graph_checker.cc
  incremental.cc
  info.cc
  row_echelon.cc
  scenario.cc
  scenario_writer.cc
  semantics.cc
  yaml_input.cc
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_domains.cc)
target_include_directories(mtmr_core PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR})
target_link_libraries(mtmr_core
  PUBLIC PkgConfig::GMPXX
  PRIVATE mtmr_geometry yaml-cpp nlohmann_json::nlohmann_json)

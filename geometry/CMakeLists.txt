# mtmr_geometry: every CGAL translation unit of the project lives here.
add_library(mtmr_geometry STATIC polygon.cc obstacles.cc visibility.cc pieces.cc regions.cc barriers.cc)
target_include_directories(mtmr_geometry
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# CGAL is header-only: a static library needs only what its code links (gmp,
# mpfr, threads).  The installed target names those (mtmrConfig.cmake finds
# them), so that a consumer of mtmr::core needs no CGAL package.
target_link_libraries(mtmr_geometry PRIVATE $<BUILD_INTERFACE:CGAL::CGAL>
  INTERFACE $<INSTALL_INTERFACE:PkgConfig::MTMR_GMP_MPFR> $<INSTALL_INTERFACE:Threads::Threads>)
if(TARGET PkgConfig::GMPXX)
  target_link_libraries(mtmr_geometry PRIVATE PkgConfig::GMPXX)
endif()
set_target_properties(mtmr_geometry PROPERTIES POSITION_INDEPENDENT_CODE ON)

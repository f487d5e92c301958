# mtmr_geometry: every CGAL translation unit of the project lives here.
add_library(mtmr_geometry STATIC polygon.cc obstacles.cc visibility.cc pieces.cc)
target_include_directories(mtmr_geometry
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(mtmr_geometry PRIVATE CGAL::CGAL)
if(TARGET PkgConfig::GMPXX)
  target_link_libraries(mtmr_geometry PRIVATE PkgConfig::GMPXX)
endif()
set_target_properties(mtmr_geometry PROPERTIES POSITION_INDEPENDENT_CODE ON)

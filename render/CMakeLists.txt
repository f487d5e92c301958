# mtmr_render: SVG pictures of realizations.  No Ceres or CGAL here.
add_library(mtmr_render STATIC svg.cc)
target_include_directories(mtmr_render
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(mtmr_render PUBLIC mtmr_realize mtmr_core)

# mtmr_realize: the numeric stage (issue 3).  Ceres and the geometry module
# stay private; the public header speaks only mtmr types.
add_library(mtmr_realize STATIC
  realize.cc model.cc proofs.cc regions.cc separation.cc region_verifier.cc recheck.cc sides.cc solve.cc planted.cc geometric_cases.cc assignment_numeric.cc)
target_include_directories(mtmr_realize
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mtmr_realize
  PUBLIC mtmr_core
  PRIVATE mtmr_geometry Ceres::ceres Eigen3::Eigen)

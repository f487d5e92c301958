# mtmr_validation: random settings and the three judges, shared by
# `mtmr crossval` (apps/crossval_command.cc) and tests/property_test.cc (issue 5).
if(TARGET mtmr_realize)
  add_library(mtmr_validation STATIC setting.cc crossval.cc)
  target_include_directories(mtmr_validation PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(mtmr_validation PUBLIC mtmr_core mtmr_realize)
endif()

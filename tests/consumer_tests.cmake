# The installed CMake package used from outside the tree (tests/consumer/,
# cmake/install.cmake): install into a temporary prefix, build, run.
add_test(NAME consumer_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(consumer_test PROPERTIES TIMEOUT 600)

# The pytest suite of the Python package (tests/python/, docs/python.md), run
# with Debian's interpreter against the package in build/python: one CTest
# test per file, so that ctest -j runs them side by side.  Plus
# python_install_test: `cmake --install` into a temporary prefix, then
# `import mtmr` from another folder.
if(TARGET mtmr_python)
  file(GLOB MTMR_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${MTMR_PYTHON_TESTS})
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME python_${name}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
      WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(python_${name} PROPERTIES
      TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${MTMR_PYTHON_DIR};MTMR_CLI=$<TARGET_FILE:mtmr>;MTMR_SOURCE_DIR=${PROJECT_SOURCE_DIR};MTMR_BINARY_DIR=${PROJECT_BINARY_DIR}")
  endforeach()
  add_test(NAME python_install_test
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python_install_test.sh ${PROJECT_BINARY_DIR}
            ${PROJECT_SOURCE_DIR} ${Python3_EXECUTABLE} ${MTMR_PYTHON_INSTALL_DIR})
  set_tests_properties(python_install_test PROPERTIES TIMEOUT 300)
endif()

# The Python module's tests (python/tests/, pytest): the bindings against the
# command line on the same seeds, and bad input raising actsee.Error with the
# command line's message. Registered where the module is built.
if(ACTSEE_PYTHON_DIR)
  execute_process(COMMAND ${ACTSEE_PYTHON_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE actsee_no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(actsee_no_pytest)
    message(STATUS "actsee: Python tests not registered (need python3-pytest and python3-numpy: scripts/install-deps)")
    return()
  endif()
  add_test(NAME python_bindings
           COMMAND ${ACTSEE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python_bindings PROPERTIES
    LABELS integration TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${ACTSEE_PYTHON_DIR};ACTSEE_BINARY=$<TARGET_FILE:actsee>;ACTSEE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

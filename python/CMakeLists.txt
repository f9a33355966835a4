# The Python module `actsee` (docs/embedding.md): pybind11 bindings
# of the table reader, the scene loader and checks, the robot-loop planner,
# the table fit, the dataset reader, the evaluation reports and perception in
# the loop.
# Built when Debian's pybind11-dev and python3-dev are present.
#
# Debian's python3-dev, pybind11-dev, python3-numpy and python3-pytest belong
# to the system interpreter; a pyenv or venv python3 earlier on PATH lacks
# them, so /usr/bin/python3 is preferred unless Python3_EXECUTABLE is given.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "actsee: Python module not built (needs python3-dev and pybind11-dev: scripts/install-deps)")
  return()
endif()

pybind11_add_module(actsee_python MODULE module.cc tables.cc fit_table.cc scenes.cc planner.cc datasets.cc evaluate.cc)
set_target_properties(actsee_python PROPERTIES OUTPUT_NAME actsee)
target_include_directories(actsee_python PRIVATE ${PROJECT_SOURCE_DIR})
# libsvm.so first: the module's svm_* calls must find libsvm 3.24 before
# libpcl_ml's older copy under the same names (models/CMakeLists.txt;
# colour_svm.cc aborts otherwise). The static archives linked in keep their
# symbols to themselves (--exclude-libs).
target_link_libraries(actsee_python PRIVATE actsee::libsvm actsee::pipeline_stages actsee::tables actsee::evaluate
                      actsee::perception actsee::datagen actsee::planner actsee::core_yaml actsee::core)
target_link_options(actsee_python PRIVATE "LINKER:--exclude-libs,ALL")
actsee_set_warnings(actsee_python)
# The stub beside the module, so that the build folder is importable as is.
configure_file(actsee.pyi ${CMAKE_CURRENT_BINARY_DIR}/actsee.pyi COPYONLY)
set(ACTSEE_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
set(ACTSEE_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)

# The prefix's site directory: lib/python3.X/dist-packages on Debian (its
# /usr/local scheme), lib/python3.X/site-packages elsewhere.
execute_process(COMMAND ${Python3_EXECUTABLE} -c
  "import sys, sysconfig; v = sys.version_info; d = 'dist-packages' if sysconfig.get_default_scheme() == 'posix_local' else 'site-packages'; print(f'lib/python{v.major}.{v.minor}/{d}', end='')"
  OUTPUT_VARIABLE actsee_site_dir)
set(ACTSEE_PYTHON_INSTALL_DIR ${actsee_site_dir} CACHE STRING "Where cmake --install puts the Python module, under the prefix")
# A shared build's module finds actsee's libraries from the site directory.
if(BUILD_SHARED_LIBS)
  file(RELATIVE_PATH actsee_python_to_lib /prefix/${ACTSEE_PYTHON_INSTALL_DIR} /prefix/${CMAKE_INSTALL_LIBDIR})
  set_target_properties(actsee_python PROPERTIES INSTALL_RPATH "$ORIGIN/${actsee_python_to_lib}")
endif()
if(ACTSEE_INSTALL)
  install(TARGETS actsee_python LIBRARY DESTINATION ${ACTSEE_PYTHON_INSTALL_DIR} COMPONENT python)
  install(FILES actsee.pyi DESTINATION ${ACTSEE_PYTHON_INSTALL_DIR} COMPONENT python)
endif()

# require_defined(<script> <var>...): fails the calling script unless each
# -D<var>=... was given.
function(require_defined script)
  foreach(var IN LISTS ARGN)
    if(NOT DEFINED ${var})
      message(FATAL_ERROR "${script}: -D${var}=... is required")
    endif()
  endforeach()
endfunction()

# install_components(<build> <prefix> <component>...): cmake --install of
# each component of the build tree <build> into <prefix>.
function(install_components build prefix)
  foreach(component IN LISTS ARGN)
    run(${CMAKE_COMMAND} --install ${build} --prefix ${prefix} --component ${component})
  endforeach()
endfunction()

# run(<command>...): runs a command, fails the calling script with its output
# when it exits non-zero, and leaves its stdout in run_output. Shared by the
# install tests of this folder.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

# expect_find_package_failure(<dir> <generator> <prefix> <components> <regex> [<languages>]):
# a project (of <languages>, default "C CXX") whose find_package(actsee 0.2
# CONFIG REQUIRED COMPONENTS ...) must fail to configure, with a message
# matching <regex>.
function(expect_find_package_failure dir generator prefix components regex)
  set(languages "C CXX")
  if(ARGC GREATER 5)
    set(languages "${ARGV5}")
  endif()
  file(MAKE_DIRECTORY ${dir})
  file(WRITE ${dir}/CMakeLists.txt
       "cmake_minimum_required(VERSION 3.22)\nproject(actsee_find_failure LANGUAGES ${languages})\n"
       "find_package(actsee 0.2 CONFIG REQUIRED COMPONENTS ${components})\n")
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${dir} -B ${dir}/build -G ${generator}
                          -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "find_package(actsee COMPONENTS ${components}) succeeded; it must fail:\n${out}")
  endif()
  # CMake wraps the package's message: compare with the white space folded.
  string(REGEX REPLACE "[ \t\r\n]+" " " text "${out}${err}")
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "find_package(actsee COMPONENTS ${components}) failed without '${regex}':\n${out}\n${err}")
  endif()
  message(STATUS "find_package(actsee COMPONENTS ${components}) failed as it must: ${regex}")
endfunction()

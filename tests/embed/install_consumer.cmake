# The installed package from outside the tree: installs the build
# into a temporary prefix, configures and builds examples/embed/ against it
# alone, checks that the consumer's link line names nothing but the planner's
# and core's archives and the standard library, checks the pkg-config file,
# runs one seeded episode, and checks that asking this prefix for an unknown
# component or for one that is not installed fails with a message naming it.
#   cmake -DBUILD_DIR=<build> -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -DGENERATOR=<gen> -P install_consumer.cmake
include(${CMAKE_CURRENT_LIST_DIR}/run_command.cmake)
require_defined(install_consumer.cmake BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR)

set(prefix ${WORK_DIR}/prefix)
set(consumer ${WORK_DIR}/consumer)
file(REMOVE_RECURSE ${WORK_DIR})
install_components(${BUILD_DIR} ${prefix} core planner)

# Only the two components were installed: the consumer cannot fall back on
# the build tree or the heavy components.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/embed -B ${consumer} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
run(${CMAKE_COMMAND} --build ${consumer})

# The link line: the consumer's object, actsee's two archives, nothing else
# but the compiler's own flags (the standard library is implicit).
# Ninja writes the libraries on a LINK_LIBRARIES line; Makefiles in link.txt.
set(link_line "")
if(EXISTS ${consumer}/build.ninja)
  file(STRINGS ${consumer}/build.ninja lines REGEX "^ *LINK_LIBRARIES = ")
  list(FILTER lines INCLUDE REGEX "libactsee_planner")
  string(JOIN " " link_line ${lines})
  set(link_files ${consumer}/build.ninja)
else()
  set(link_files ${consumer}/CMakeFiles/robot_loop.dir/link.txt)
  file(READ ${link_files} link_line)
endif()
if(link_line STREQUAL "")
  message(FATAL_ERROR "no link line naming libactsee_planner.a in ${link_files}")
endif()
if(NOT link_line MATCHES "libactsee_core\\.a")
  message(FATAL_ERROR "link line lacks libactsee_core.a: ${link_line}")
endif()
string(REGEX MATCHALL "[^ ]+\\.(a|so)[^ ]*|-l[^ ]+" libraries "${link_line}")
foreach(library IN LISTS libraries)
  if(NOT library MATCHES "libactsee_(planner|core)\\.a$")
    message(FATAL_ERROR "the consumer links ${library}, beyond actsee's planner and core: ${link_line}")
  endif()
endforeach()
message(STATUS "link line: ${link_line}")

# The pkg-config file gives the same two archives.
find_program(PKG_CONFIG pkg-config)
if(PKG_CONFIG)
  file(GLOB_RECURSE pc_files ${prefix}/*/actsee-planner.pc)
  list(LENGTH pc_files n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "expected one actsee-planner.pc under ${prefix}, found: ${pc_files}")
  endif()
  get_filename_component(pc_dir ${pc_files} DIRECTORY)
  set(ENV{PKG_CONFIG_PATH} ${pc_dir})
  run(${PKG_CONFIG} --libs --cflags actsee-planner)
  string(STRIP "${run_output}" flags)
  if(NOT flags MATCHES "-lactsee_planner -lactsee_core" OR NOT flags MATCHES "-I[^ ]*/include/actsee")
    message(FATAL_ERROR "pkg-config actsee-planner gave: ${flags}")
  endif()
  string(REGEX MATCH "-I([^ ]*/include/actsee)" _ "${flags}")
  if(NOT EXISTS ${CMAKE_MATCH_1}/planner/robot_planner.h)
    message(FATAL_ERROR "pkg-config's include folder ${CMAKE_MATCH_1} lacks planner/robot_planner.h")
  endif()
  message(STATUS "pkg-config: ${flags}")
  # The flags as docs/embedding.md uses them, through the shell's $(...),
  # which keeps every character pkg-config prints: a file that reads
  # core/version.h compiles, links and prints the version.
  find_program(CXX_FOR_PC NAMES c++ g++ clang++)
  if(CXX_FOR_PC)
    file(WRITE ${WORK_DIR}/pc/version.cc
         "#include <cstdio>\n#include \"core/version.h\"\n#include \"planner/robot_planner.h\"\n"
         "int main() { std::puts(actsee::kVersion); }\n")
    run(sh -c "${CXX_FOR_PC} -std=c++17 ${WORK_DIR}/pc/version.cc -o ${WORK_DIR}/pc/version \
$(${PKG_CONFIG} --cflags --libs actsee-planner)")
    run(${WORK_DIR}/pc/version)
    string(STRIP "${run_output}" printed)
    run(${PKG_CONFIG} --modversion actsee-planner)
    string(STRIP "${run_output}" version)
    if(NOT printed STREQUAL version)
      message(FATAL_ERROR "built with pkg-config's flags, actsee::kVersion is '${printed}', not '${version}'")
    endif()
  endif()
endif()

# One seeded episode on case 2 ends with the find.
run(${consumer}/robot_loop --seed 3 --trials 50)
message(STATUS "robot_loop:\n${run_output}")
if(NOT run_output MATCHES "DECLARE_FIND\\(0\\) reward 10")
  message(FATAL_ERROR "the episode did not end by finding object 0:\n${run_output}")
endif()
# A component this actsee does not have, and one it has but this prefix
# lacks (the heavy components were not installed): find_package fails and
# says which.
expect_find_package_failure(${WORK_DIR}/unknown ${GENERATOR} ${prefix} "planner nosuch"
                            "unknown component 'nosuch' \\(this actsee has: [a-z, ]*planner")
expect_find_package_failure(${WORK_DIR}/absent ${GENERATOR} ${prefix} "tables"
                            "component 'yaml' is not installed")
file(REMOVE_RECURSE ${WORK_DIR})

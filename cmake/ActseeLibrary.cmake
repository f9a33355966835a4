# The shape every stage library shares, in one place:
#   actsee_add_library(<stage> SOURCES ... [PUBLIC libs...] [PRIVATE libs...])
# makes actsee_<stage> and its alias actsee::<stage>, puts the repository
# root on its public include path (#include "core/scene.h"), links the
# libraries given and sets the shared warnings (ActseeWarnings.cmake).
# Position independent, so that the installed archives can go into a shared
# library (a robot's, or the Python module).
# Anything particular to one stage (SYSTEM include folders, the libsvm
# archive in models/) stays in that stage's CMakeLists.txt.
function(actsee_add_library stage)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(L_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "actsee_add_library(${stage}): unknown arguments ${L_UNPARSED_ARGUMENTS}")
  endif()
  set(target actsee_${stage})
  add_library(${target} ${L_SOURCES})
  add_library(actsee::${stage} ALIAS ${target})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(${target} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  actsee_set_warnings(${target})
endfunction()

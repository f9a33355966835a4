# The installed CMake package (issue 15, docs/embedding.md): each component
# installs its targets, its headers under include/actsee/ and its own export
# file; actsee-config.cmake loads the components asked for, finding each
# one's third-party dependencies (find_dependency) and the components it needs.
#   actsee_install_component(<component> TARGETS t... HEADER_DIRS d... [REQUIRES c...]
#                            [DEPENDENCIES "<find_dependency arguments>"...])
# then, once all are declared, actsee_write_package() in the top-level CMakeLists.txt.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ACTSEE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/actsee)
set(ACTSEE_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/actsee)

function(actsee_install_component component)
  cmake_parse_arguments(C "" "" "TARGETS;HEADER_DIRS;REQUIRES;DEPENDENCIES" ${ARGN})
  if(C_UNPARSED_ARGUMENTS OR NOT C_TARGETS)
    message(FATAL_ERROR "actsee_install_component(${component}): bad arguments ${C_UNPARSED_ARGUMENTS}")
  endif()
  foreach(target IN LISTS C_TARGETS)
    string(REGEX REPLACE "^actsee_" "" name ${target})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
    target_include_directories(${target} INTERFACE $<INSTALL_INTERFACE:${ACTSEE_INSTALL_INCLUDEDIR}>)
  endforeach()
  install(TARGETS ${C_TARGETS} EXPORT actsee-${component}-targets COMPONENT ${component}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  foreach(dir IN LISTS C_HEADER_DIRS)
    file(GLOB headers ${PROJECT_SOURCE_DIR}/${dir}/*.h)
    install(FILES ${headers} DESTINATION ${ACTSEE_INSTALL_INCLUDEDIR}/${dir} COMPONENT ${component})
  endforeach()
  install(EXPORT actsee-${component}-targets NAMESPACE actsee:: DESTINATION ${ACTSEE_INSTALL_CMAKEDIR}
          COMPONENT ${component})
  set_property(GLOBAL APPEND PROPERTY ACTSEE_COMPONENTS ${component})
  set_property(GLOBAL PROPERTY ACTSEE_REQUIRES_${component} "${C_REQUIRES}")
  set_property(GLOBAL PROPERTY ACTSEE_DEPENDENCIES_${component} "${C_DEPENDENCIES}")
endfunction()

# Writes and installs actsee-config.cmake, its version file (SameMinorVersion:
# 0.x releases may change the API between minor versions) and the planner's
# pkg-config file.
function(actsee_write_package)
  get_property(components GLOBAL PROPERTY ACTSEE_COMPONENTS)
  set(ACTSEE_COMPONENT_TABLE "set(_actsee_known_components ${components})\n")
  foreach(component IN LISTS components)
    get_property(requires GLOBAL PROPERTY ACTSEE_REQUIRES_${component})
    get_property(dependencies GLOBAL PROPERTY ACTSEE_DEPENDENCIES_${component})
    string(APPEND ACTSEE_COMPONENT_TABLE "set(_actsee_requires_${component} ${requires})\n")
    string(APPEND ACTSEE_COMPONENT_TABLE "set(_actsee_dependencies_${component}")
    foreach(dependency IN LISTS dependencies)
      string(APPEND ACTSEE_COMPONENT_TABLE " \"${dependency}\"")
    endforeach()
    string(APPEND ACTSEE_COMPONENT_TABLE ")\n")
  endforeach()
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/actsee-config.cmake.in
                                ${PROJECT_BINARY_DIR}/actsee-config.cmake
                                INSTALL_DESTINATION ${ACTSEE_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/actsee-config-version.cmake
                                   VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/actsee-config.cmake ${PROJECT_BINARY_DIR}/actsee-config-version.cmake
          DESTINATION ${ACTSEE_INSTALL_CMAKEDIR} COMPONENT core)
  # The .pc file finds the prefix from where it lies, so the package can be
  # installed anywhere (cmake --install --prefix).
  file(RELATIVE_PATH ACTSEE_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/actsee-planner.pc.in ${PROJECT_BINARY_DIR}/actsee-planner.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/actsee-planner.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
          COMPONENT planner)
endfunction()

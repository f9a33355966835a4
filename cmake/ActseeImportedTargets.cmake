# The imported targets actsee makes for the dependencies that ship no CMake
# targets of their own: HDF5 (FindHDF5's variables), libsvm (a bare library
# and header) and cmark-gfm (Debian's libcmark-gfm-dev has a pkg-config file
# for the core library only, libcmark-gfm-extensions-dev none). One
# definition of each, used by the build (ActseeDependencies.cmake) and
# installed with the package, where the datagen, models and pipeline
# components re-create them in the consumer.
#   actsee_import_hdf5([REQUIRED])    -> actsee::hdf5: the serial C library (actsee uses
#                                        HDF5's C API only, not libhdf5_cpp)
#   actsee_import_libsvm([REQUIRED])  -> actsee::libsvm (shared) and actsee::libsvm_static
#                                        (libsvm.a, where the system has it)
#   actsee_import_cmark_gfm([REQUIRED]) -> actsee::cmark_gfm: GitHub-flavoured Markdown to
#                                        HTML with its core extensions (tables)
# Without REQUIRED a missing dependency leaves the target undefined.

# Without the C language enabled FindHDF5 stops the configure with a
# try_compile error that names neither actsee nor the fix, so the target is
# then left undefined and ACTSEE_IMPORT_hdf5_WHY says what to do.
macro(actsee_import_hdf5)
  get_property(_actsee_languages GLOBAL PROPERTY ENABLED_LANGUAGES)
  if(NOT TARGET actsee::hdf5 AND NOT "C" IN_LIST _actsee_languages)
    set(ACTSEE_IMPORT_hdf5_WHY
        "FindHDF5 compiles a C test, so the consumer must enable C: project(NAME LANGUAGES C CXX)")
  elseif(NOT TARGET actsee::hdf5)
    # libpcl-dev also installs the MPI flavour; actsee is built against the serial one.
    set(HDF5_PREFER_PARALLEL FALSE)
    find_package(HDF5 ${ARGN} COMPONENTS C)
    if(HDF5_FOUND)
      add_library(actsee::hdf5 INTERFACE IMPORTED)
      target_include_directories(actsee::hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
      target_link_libraries(actsee::hdf5 INTERFACE ${HDF5_C_LIBRARIES})
      target_compile_definitions(actsee::hdf5 INTERFACE ${HDF5_DEFINITIONS})
    endif()
  endif()
endmacro()

macro(actsee_import_libsvm)
  if(NOT TARGET actsee::libsvm)
    find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h ${ARGN})
    find_library(LIBSVM_LIBRARY NAMES svm ${ARGN})
    find_library(ACTSEE_LIBSVM_STATIC NAMES libsvm.a)
    if(LIBSVM_INCLUDE_DIR AND LIBSVM_LIBRARY)
      add_library(actsee::libsvm INTERFACE IMPORTED)
      target_include_directories(actsee::libsvm SYSTEM INTERFACE ${LIBSVM_INCLUDE_DIR})
      target_link_libraries(actsee::libsvm INTERFACE ${LIBSVM_LIBRARY})
    endif()
    if(ACTSEE_LIBSVM_STATIC AND LIBSVM_INCLUDE_DIR)
      add_library(actsee::libsvm_static STATIC IMPORTED)
      set_target_properties(actsee::libsvm_static PROPERTIES IMPORTED_LOCATION ${ACTSEE_LIBSVM_STATIC})
      target_include_directories(actsee::libsvm_static SYSTEM INTERFACE ${LIBSVM_INCLUDE_DIR})
    endif()
  endif()
endmacro()

macro(actsee_import_cmark_gfm)
  if(NOT TARGET actsee::cmark_gfm)
    find_path(CMARK_GFM_INCLUDE_DIR cmark-gfm.h ${ARGN})
    find_path(CMARK_GFM_EXTENSIONS_INCLUDE_DIR cmark-gfm-core-extensions.h ${ARGN})
    find_library(CMARK_GFM_LIBRARY NAMES cmark-gfm ${ARGN})
    find_library(CMARK_GFM_EXTENSIONS_LIBRARY NAMES cmark-gfm-extensions ${ARGN})
    if(CMARK_GFM_INCLUDE_DIR AND CMARK_GFM_EXTENSIONS_INCLUDE_DIR AND CMARK_GFM_LIBRARY
       AND CMARK_GFM_EXTENSIONS_LIBRARY)
      add_library(actsee::cmark_gfm INTERFACE IMPORTED)
      target_include_directories(actsee::cmark_gfm SYSTEM INTERFACE ${CMARK_GFM_INCLUDE_DIR}
                                 ${CMARK_GFM_EXTENSIONS_INCLUDE_DIR})
      # The extensions library calls into the core one: it comes first.
      target_link_libraries(actsee::cmark_gfm INTERFACE ${CMARK_GFM_EXTENSIONS_LIBRARY}
                            ${CMARK_GFM_LIBRARY})
    endif()
  endif()
endmacro()

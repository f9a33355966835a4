# actsee::models: ColourSvm (libsvm) and PositionRegressor (OpenCV ml), with
# the model directory they are saved in. libsvm and OpenCV stay PRIVATE: no
# type of theirs appears in a models/ header (DESIGN.md section 2).
actsee_add_library(models SOURCES
  colour_svm.cc
  colour_svm_io.cc
  manifest.cc
  position_regressor.cc
  PUBLIC actsee::core actsee::datagen
  PRIVATE ${OpenCV_LIBS} nlohmann_json::nlohmann_json fmt::fmt)

# PCL's libpcl_ml (pulled in by pcl_segmentation, which datagen links) holds
# its own older copy of libsvm under the same C names (svm_train, ...) with a
# different `struct svm_model` layout. Linked beside it, the shared libsvm
# loses: --as-needed drops it and every svm_* call lands in PCL's copy (a
# crash). The static archive, linked whole, puts libsvm 3.24 in the binary
# itself, which wins over any shared library. colour_svm.cc checks
# libsvm_version at run time as well.
find_library(ACTSEE_LIBSVM_STATIC NAMES libsvm.a)
if(ACTSEE_LIBSVM_STATIC)
  if(NOT TARGET actsee_libsvm_static)
    add_library(actsee_libsvm_static STATIC IMPORTED)
    set_target_properties(actsee_libsvm_static PROPERTIES IMPORTED_LOCATION ${ACTSEE_LIBSVM_STATIC})
  endif()
  target_include_directories(actsee_models SYSTEM PRIVATE ${LIBSVM_INCLUDE_DIR})
  target_link_libraries(actsee_models PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,actsee_libsvm_static>")
else()
  target_link_libraries(actsee_models PRIVATE actsee::libsvm)
endif()

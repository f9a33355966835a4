# actsee::models: ColourSvm (libsvm) and PositionRegressor (OpenCV ml), with
# the model directory they are saved in. libsvm and OpenCV stay PRIVATE: no
# type of theirs appears in a models/ header (docs/design.md section 2).
actsee_add_library(models SOURCES
  colour_svm.cc
  colour_svm_io.cc
  colour_svm_text.cc
  manifest.cc
  position_regressor.cc
  PUBLIC actsee::core actsee::datagen nlohmann_json::nlohmann_json  # models/manifest.h includes it
  PRIVATE ${OpenCV_LIBS} fmt::fmt)

# PCL's libpcl_ml (pulled in by pcl_segmentation, which datagen links) holds
# its own older copy of libsvm under the same C names (svm_train, ...) with a
# different `struct svm_model` layout. Linked beside it, the shared libsvm
# loses: --as-needed drops it and every svm_* call lands in PCL's copy (a
# crash). The static archive, linked whole, puts libsvm 3.24 in the binary
# itself, which wins over any shared library. colour_svm.cc checks
# libsvm_version at run time as well. Debian's libsvm.a is not position
# independent, so a shared library or a module (a shared build's
# libactsee_models.so, the Python module) links libsvm.so instead, which
# must then come before libpcl_ml in the lookup order (python/CMakeLists.txt
# puts it first); the run-time check above aborts where it does not.
if(TARGET actsee::libsvm_static)
  target_include_directories(actsee_models SYSTEM PRIVATE ${LIBSVM_INCLUDE_DIR})
  target_link_libraries(actsee_models PRIVATE
    "$<IF:$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>,$<LINK_LIBRARY:WHOLE_ARCHIVE,actsee::libsvm_static>,actsee::libsvm>")
else()
  target_link_libraries(actsee_models PRIVATE actsee::libsvm)
endif()

if(ACTSEE_INSTALL)
  actsee_install_component(models TARGETS actsee_models HEADER_DIRS models REQUIRES core datagen
    DEPENDENCIES "nlohmann_json 3" fmt "OpenCV COMPONENTS core imgproc imgcodecs ml" IMPORTS libsvm)
endif()

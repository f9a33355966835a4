actsee_add_test(models_colour_svm_test SOURCES colour_svm_test.cc LIBS actsee::models)
# The test calls libsvm's own reader on the written model file.
target_include_directories(models_colour_svm_test SYSTEM PRIVATE ${LIBSVM_INCLUDE_DIR})
actsee_add_test(models_position_regressor_test SOURCES position_regressor_test.cc LIBS actsee::models)

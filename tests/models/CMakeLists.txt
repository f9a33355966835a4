actsee_add_test(models_colour_svm_test SOURCES colour_svm_test.cc LIBS actsee::models)
actsee_add_test(models_position_regressor_test SOURCES position_regressor_test.cc LIBS actsee::models)

actsee_add_test(datagen_dataset_test SOURCES dataset_test.cc LIBS actsee::datagen actsee::hdf5)

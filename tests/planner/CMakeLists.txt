actsee_add_test(table_reader_test SOURCES table_reader_test.cc LIBS actsee::planner)

actsee_add_test(table_format_test SOURCES table_format_test.cc LIBS actsee::tables actsee::planner)

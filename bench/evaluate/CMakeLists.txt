# Report time on a synthetic test set (prints JSON; see docs/evaluate.md).
add_executable(evaluate_report_bench report_bench.cc)
target_include_directories(evaluate_report_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(evaluate_report_bench PRIVATE actsee::evaluate)
actsee_set_warnings(evaluate_report_bench)

# Tests of the pipeline (pipeline/), mirroring its files.
actsee_add_test(pipeline_stage_runner_test SOURCES stage_runner_test.cc LIBS actsee::pipeline)
actsee_add_test(pipeline_config_test SOURCES pipeline_config_test.cc LIBS actsee::pipeline)

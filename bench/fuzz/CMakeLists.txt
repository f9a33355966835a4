# The libFuzzer targets of the three readers of untrusted files (the planner's
# table reader, the dataset reader, the scene loader), built only by the
# `fuzz` preset (clang, ACTSEE_BUILD_FUZZERS=ON; `scripts/test fuzz`). Each
# compiles the few sources it fuzzes, instrumented with ASan and UBSan, and
# is run by a ctest (labels slow and fuzz) for a fixed number of inputs from
# a fixed -seed, so the same build always runs the same inputs.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ACTSEE_BUILD_FUZZERS needs clang (libFuzzer): use the fuzz preset")
endif()

set(ACTSEE_FUZZ_RUNS 20000 CACHE STRING "Inputs the table and scene fuzzer ctests run")
# Each dataset input goes through libhdf5 several times (about half draw a
# new dataset, which the writer writes; the file is damaged and read in
# memory; one in eight is merged on disk): under ASan about 3.7 ms of CPU
# for the structure-aware fuzzer and 3.1 ms for the byte fuzzer (4.2 and
# 3.4 ms when the files went through /dev/shm), so these run fewer inputs:
# 2 200, in the time 2 000 took then.
set(ACTSEE_FUZZ_DATASET_RUNS 2200 CACHE STRING "Inputs the dataset fuzzer ctests run")
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

# actsee_add_fuzzer(<name> SOURCES ... LIBS ... MAX_LEN <bytes> RUNS <inputs>)
function(actsee_add_fuzzer name)
  cmake_parse_arguments(F "" "MAX_LEN;RUNS" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ACTSEE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE ${fuzz_flags})
  target_link_options(${name} PRIVATE ${fuzz_flags})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  actsee_set_warnings(${name})
  # A fresh corpus each run (the fuzzer writes its own seeds into it), so the
  # inputs depend only on the build and -seed.
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  add_test(NAME ${name}_corpus COMMAND ${CMAKE_COMMAND} -E rm -rf ${corpus})
  set_tests_properties(${name}_corpus PROPERTIES FIXTURES_SETUP ${name}_corpus LABELS "slow;fuzz")
  add_test(NAME ${name} COMMAND ${name} -seed=1 -runs=${F_RUNS} -max_len=${F_MAX_LEN}
                                -print_final_stats=1 ${corpus})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED ${name}_corpus LABELS "slow;fuzz"
    TIMEOUT 3600
    # libhdf5 asks malloc for absurd sizes on some damaged files and handles
    # the refusal (a null return is not a crash); a small quarantine keeps
    # its many short-lived allocations from costing a page fault each;
    # lsan.supp holds libhdf5's own leaks on error paths.
    ENVIRONMENT "ASAN_OPTIONS=allocator_may_return_null=1:quarantine_size_mb=16:max_malloc_fill_size=0;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp;UBSAN_OPTIONS=print_stacktrace=1")
endfunction()

actsee_add_fuzzer(table_reader_fuzzer MAX_LEN 4096 RUNS ${ACTSEE_FUZZ_RUNS}
  SOURCES ${PROJECT_SOURCE_DIR}/bench/tables/table_reader_fuzzer.cc
          ${PROJECT_SOURCE_DIR}/tables/table_file.cc
  LIBS actsee::planner fmt::fmt)

# The dataset reader and writer alone, with the world's JSON (the reference
# camera's camera_json), not the rest of actsee::datagen, which needs OpenCV
# and PCL; compiled once for both dataset fuzzers.
set(dataset_sources dataset_io.cc dataset_read.cc feature_spec.cc hdf5_file.cc world_json.cc)
list(TRANSFORM dataset_sources PREPEND ${PROJECT_SOURCE_DIR}/datagen/)
add_library(actsee_fuzz_dataset OBJECT ${dataset_sources})
target_include_directories(actsee_fuzz_dataset PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(actsee_fuzz_dataset PUBLIC actsee::core actsee::hdf5 nlohmann_json::nlohmann_json)
actsee_add_fuzzer(dataset_reader_fuzzer MAX_LEN 4096 RUNS ${ACTSEE_FUZZ_DATASET_RUNS}
  SOURCES ${PROJECT_SOURCE_DIR}/bench/datagen/dataset_reader_fuzzer.cc
  LIBS actsee_fuzz_dataset)
actsee_add_fuzzer(dataset_bytes_fuzzer MAX_LEN 4096 RUNS ${ACTSEE_FUZZ_DATASET_RUNS}
  SOURCES ${PROJECT_SOURCE_DIR}/bench/datagen/dataset_bytes_fuzzer.cc
  LIBS actsee_fuzz_dataset)

actsee_add_fuzzer(scene_loader_fuzzer MAX_LEN 4096 RUNS ${ACTSEE_FUZZ_RUNS}
  SOURCES ${PROJECT_SOURCE_DIR}/bench/core/scene_loader_fuzzer.cc
  LIBS actsee::core_yaml)

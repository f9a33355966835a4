# The scripts under scripts/ that a test can run without their outside
# world: scripts/slurm through the array's SLURM_* variables and a stand-in
# sbatch (no cluster).
add_test(NAME scripts_slurm_table1
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_table1_test.sh $<TARGET_FILE:actsee> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm_table1)
set_tests_properties(scripts_slurm_table1 PROPERTIES LABELS integration TIMEOUT 300)

# The tree stays clang-formatted and within 100 columns (C++ files).
add_test(NAME format_check COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format_check PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# No C++ file over 600 lines.
add_test(NAME file_length_check
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/file_length_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(file_length_check PROPERTIES TIMEOUT 60)

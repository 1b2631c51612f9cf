poise_test(study_test SOURCES study_test.cc DEPS poise::study LABELS sim)
target_compile_definitions(study_test PRIVATE POISE_BINARY="$<TARGET_FILE:poise>")
add_dependencies(study_test poise)
# a real single-node Slurm (skipped, with the reason, where it cannot start)
add_test(NAME Slurm.AStudyRunsAsAJobArrayAndMergesAsLocally
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh)
set_tests_properties(Slurm.AStudyRunsAsAJobArrayAndMergesAsLocally PROPERTIES
  LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE
  ENVIRONMENT "POISE_BINARY=$<TARGET_FILE:poise>")

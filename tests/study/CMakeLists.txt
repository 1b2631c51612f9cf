poise_test(study_test SOURCES study_test.cc DEPS poise::study LABELS sim)
target_compile_definitions(study_test PRIVATE POISE_BINARY="$<TARGET_FILE:poise>")
add_dependencies(study_test poise)

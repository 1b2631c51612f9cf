add_executable(poise_serve_bench serve_bench.cc)
target_compile_options(poise_serve_bench PRIVATE ${POISE_WARNINGS})
target_compile_definitions(poise_serve_bench PRIVATE POISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(poise_serve_bench PRIVATE poise::serve)

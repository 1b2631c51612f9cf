add_executable(poise main.cc cli.cc exit_codes.cc run_command.cc push_limit_command.cc sweep_command.cc plot_command.cc serve_command.cc study_command.cc
  fault_command.cc robot_command.cc gnuplot.cc view_command.cc record_command.cc)
target_compile_options(poise PRIVATE ${POISE_WARNINGS})
target_compile_definitions(poise PRIVATE POISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(poise PRIVATE poise::sim poise::serve poise::viewer poise::urdf poise::study CLI11::CLI11 fmt::fmt)
# the binary lands at the top of the build tree: build/poise
set_target_properties(poise PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

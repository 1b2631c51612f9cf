poise_test(sim_unit_test
  SOURCES push_test.cc stance_schedule_test.cc control_delay_test.cc contact_scheduler_test.cc
  DEPS poise::sim)
poise_test(balance_picture_test SOURCES balance_picture_test.cc DEPS poise::sim LABELS sim)
poise_test(sim_test SOURCES stance_test.cc DEPS poise::sim LABELS sim)
poise_test(contact_creep_test SOURCES contact_creep_test.cc DEPS poise::sim LABELS sim)
poise_test(push_limit_test SOURCES push_limit_test.cc DEPS poise::sim LABELS sim)
poise_test(cli_test SOURCES cli_test.cc DEPS poise::sim LABELS sim)
target_compile_definitions(cli_test PRIVATE POISE_BINARY="$<TARGET_FILE:poise>")
add_dependencies(cli_test poise)
poise_test(hostile_input_test SOURCES hostile_input_test.cc DEPS poise::sim LABELS sim)
target_compile_definitions(hostile_input_test PRIVATE POISE_BINARY="$<TARGET_FILE:poise>")
add_dependencies(hostile_input_test poise)
poise_test(plot_input_test SOURCES plot_input_test.cc DEPS poise::sim LABELS sim)
target_compile_definitions(plot_input_test PRIVATE POISE_BINARY="$<TARGET_FILE:poise>")
add_dependencies(plot_input_test poise)
poise_test(fault_test SOURCES fault_test.cc DEPS poise::sim LABELS sim)
poise_test(robustness_test SOURCES robustness_test.cc DEPS poise::sim LABELS sim)
poise_test(one_foot_test SOURCES one_foot_test.cc DEPS poise::sim LABELS sim)
poise_test(step_planner_test SOURCES step_planner_test.cc DEPS poise::sim LABELS sim)
poise_test(metrics_test SOURCES metrics_test.cc DEPS poise::sim LABELS sim)
poise_test(shared_robots_test SOURCES shared_robots_test.cc DEPS poise::sim LABELS sim)
poise_test(runner_parts_test SOURCES sensor_model_test.cc disturbances_test.cc DEPS poise::sim
           LABELS sim)
# replaces the global allocation functions, so it gets an executable of its own
poise_test(runner_alloc_test SOURCES runner_alloc_test.cc DEPS poise::sim LABELS sim)
# the robot classes of scripts/make_variants.py, generated at test time
poise_test(variants_test SOURCES variants_test.cc DEPS poise::sim LABELS sim)

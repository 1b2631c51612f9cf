poise_test(control_test
  SOURCES wrench_law_test.cc distributor_test.cc torque_mapper_test.cc
          balance_controller_test.cc capture_point_test.cc inverse_dynamics_test.cc
          push_observer_test.cc model_gains_test.cc static_stance_test.cc preset_fields_test.cc
  DEPS poise::control)
# replaces the global operator new/delete, so it gets an executable of its own
poise_test(control_alloc_test SOURCES balance_controller_alloc_test.cc DEPS poise::control)

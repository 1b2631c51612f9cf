poise_layer(control
  SOURCES robot_state.cc preset.cc wrench_law.cc distributor.cc torque_mapper.cc
          balance_controller.cc capture_point.cc inverse_dynamics.cc push_observer.cc
          model_gains.cc static_stance.cc preset_fields.cc
  DEPS poise::math poise::qp)

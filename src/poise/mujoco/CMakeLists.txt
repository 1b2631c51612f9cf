poise_layer(mujoco
  SOURCES error_handlers.cc model.cc robot_config.cc robot.cc foot_geometry.cc robot_check.cc
  DEPS poise::control mujoco::mujoco yaml-cpp)

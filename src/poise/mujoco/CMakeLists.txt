poise_layer(mujoco
  SOURCES error_handlers.cc model.cc robot_config.cc robot.cc
  DEPS poise::control mujoco::mujoco yaml-cpp)

poise_layer(mujoco
  SOURCES error_handlers.cc model.cc robot.cc foot_geometry.cc leg_bend.cc robot_check.cc
  DEPS poise::control poise::config poise::io mujoco::mujoco)

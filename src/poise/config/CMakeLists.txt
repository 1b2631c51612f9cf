poise_layer(config
  SOURCES robot_config.cc presets.cc
  DEPS poise::control yaml-cpp)

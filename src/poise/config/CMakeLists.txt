poise_layer(config
  SOURCES robot_config.cc presets.cc
  DEPS poise::control poise::io yaml-cpp)

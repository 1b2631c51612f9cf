poise_layer(sim
  SOURCES push.cc metrics.cc runner.cc csv_log.cc
  DEPS poise::mujoco fmt::fmt nlohmann_json::nlohmann_json)

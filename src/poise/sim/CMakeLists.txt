poise_layer(sim
  SOURCES push.cc stance_schedule.cc metrics.cc sensor_model.cc disturbances.cc
          contact_scheduler.cc runner.cc csv_log.cc stance_geometry.cc push_limit.cc
          push_sweep.cc faults.cc faulty_model.cc balance_picture.cc robot_presets.cc
          contact_creep.cc step_planner.cc
  DEPS poise::mujoco poise::io fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)

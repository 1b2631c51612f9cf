poise_test(mujoco_test
  SOURCES jacobian_test.cc robot_check_test.cc error_handler_test.cc leg_bend_test.cc
  DEPS poise::mujoco)

# The robot config parser and the preset resolution; the names a config gives are checked
# against the models by mujoco::Robot, so these tests load models too.
poise_test(config_test SOURCES robot_config_test.cc DEPS poise::sim)

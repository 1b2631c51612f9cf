poise_layer(math SOURCES rotation.cc contact_map.cc wrench_cone.cc DEPS Eigen3::Eigen)

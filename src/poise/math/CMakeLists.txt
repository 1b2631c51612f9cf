poise_layer(math
  SOURCES rotation.cc contact_map.cc wrench_cone.cc support_polygon.cc push_bounds.cc small_lu.cc
  DEPS Eigen3::Eigen)

poise_test(math_test
  SOURCES rotation_test.cc contact_map_test.cc wrench_cone_test.cc push_bounds_test.cc small_lu_test.cc
          support_polygon_test.cc
  DEPS poise::math)

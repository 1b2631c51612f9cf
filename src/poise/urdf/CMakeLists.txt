poise_layer(urdf
  SOURCES inertia.cc meshes.cc import.cc
  DEPS poise::mujoco poise::io tinyxml2::tinyxml2 fmt::fmt)

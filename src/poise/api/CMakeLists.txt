poise_layer(api
  SOURCES controller.cc simulation.cc studies.cc
  DEPS poise::sim)

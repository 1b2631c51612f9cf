poise_layer(api
  SOURCES controller.cc
  DEPS poise::sim)

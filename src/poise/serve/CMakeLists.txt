poise_layer(serve
  SOURCES protocol.cc server.cc
  DEPS poise::api cppzmq nlohmann_json::nlohmann_json)

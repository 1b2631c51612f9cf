poise_layer(io SOURCES files.cc)

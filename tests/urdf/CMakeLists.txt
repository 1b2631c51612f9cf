poise_test(urdf_import_test SOURCES import_test.cc DEPS poise::urdf poise::sim LABELS sim)

poise_test(serve_test SOURCES serve_test.cc DEPS poise::serve LABELS sim)

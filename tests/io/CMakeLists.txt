poise_test(io_test SOURCES files_test.cc DEPS poise::io)

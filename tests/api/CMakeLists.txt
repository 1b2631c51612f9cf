poise_test(api_test SOURCES controller_test.cc DEPS poise::api LABELS sim)
poise_test(api_alloc_test SOURCES compute_alloc_test.cc DEPS poise::api LABELS sim)

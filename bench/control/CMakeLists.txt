poise_bench(poise_control_bench SOURCES control_bench.cc DEPS poise::sim poise::api)

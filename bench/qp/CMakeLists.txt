poise_bench(poise_qp_bench SOURCES qp_bench.cc DEPS poise::qp)

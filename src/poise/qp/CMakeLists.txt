poise_layer(qp SOURCES dense_qp.cc kkt.cc instance_file.cc DEPS Eigen3::Eigen poise::math)

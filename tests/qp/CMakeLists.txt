# dense_qp_test compiles the solver sources itself, with EIGEN_RUNTIME_NO_MALLOC and without
# NDEBUG, so that Eigen's heap-allocation check is armed inside Solve.
poise_test(poise_qp_dense_qp_test
  SOURCES dense_qp_test.cc
          ${PROJECT_SOURCE_DIR}/src/poise/qp/dense_qp.cc
          ${PROJECT_SOURCE_DIR}/src/poise/qp/kkt.cc
  DEPS Eigen3::Eigen)
target_include_directories(poise_qp_dense_qp_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(poise_qp_dense_qp_test PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(poise_qp_dense_qp_test PRIVATE -UNDEBUG)

poise_test(poise_qp_instance_file_test SOURCES instance_file_test.cc DEPS poise::qp)

# Ipopt (coinor-libipopt-dev) is the reference solver; Clp's QP simplex returned wrong optima
# on about 1% of random problems, so it is not used.
# scripts/setup.sh installs it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
poise_test(poise_qp_reference_solver_test SOURCES reference_solver_test.cc
  DEPS poise::qp PkgConfig::IPOPT)

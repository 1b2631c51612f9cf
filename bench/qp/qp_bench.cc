// Median time per solve of DenseQpSolver on the shared contact-wrench QP families, next to
// the "Cholesky floor": a preallocated Eigen LLT factor-and-solve of the same H.

#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "poise/qp/dense_qp.h"
#include "poise/qp/instance_file.h"

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

// passes over each family's instances per benchmark run.
constexpr int kPasses = 20;
// empty timed sections used to estimate the clock's own cost.
constexpr int kClockSamples = 10001;

std::string QpDir() {
  const char* env = std::getenv("POISE_SHARED");
  const std::string shared = env != nullptr && *env != '\0' ? env : POISE_SHARED_DIR;
  return shared + "/bench/qp";
}

double NanosecondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::nano>(b - a).count();
}

double Median(std::vector<double>* v) {
  const auto mid = v->begin() + v->size() / 2;
  std::nth_element(v->begin(), mid, v->end());
  return *mid;
}

double Quantile(std::vector<double>* v, double q) {
  const auto at = v->begin() + static_cast<long>(q * (v->size() - 1));
  std::nth_element(v->begin(), at, v->end());
  return *at;
}

// median cost of reading the clock twice around nothing.
double ClockOverheadNs() {
  std::vector<double> samples(kClockSamples);
  for (double& s : samples) {
    const auto t0 = Clock::now();
    const auto t1 = Clock::now();
    s = NanosecondsBetween(t0, t1);
  }
  return Median(&samples);
}

// one family: each iteration copies the next instance into working buffers (so its data is in
// cache, as in a control loop that just built it), then times the solver and the floor.
void BM_QpFamily(benchmark::State& state, const poise::qp::QpInstanceSet* set, bool warm) {
  const int n = set->n;
  const int m = set->m;
  poise::qp::SolverOptions opts;
  opts.warm_start = warm;
  poise::qp::DenseQpSolver solver(n, 0, m, opts);
  Eigen::LLT<Eigen::MatrixXd> llt(n);
  Eigen::MatrixXd H(n, n);
  Eigen::MatrixXd C(m, n);
  Eigen::VectorXd g(n);
  Eigen::VectorXd d(m);
  Eigen::VectorXd x(n);
  Eigen::VectorXd x_chol(n);
  const size_t count = set->instances.size();
  std::vector<double> solve_ns;
  std::vector<double> chol_ns;
  solve_ns.reserve(count * kPasses);
  chol_ns.reserve(count * kPasses);
  const double clock_ns = ClockOverheadNs();
  long iterations = 0;
  long failures = 0;
  size_t i = 0;

  for (auto _ : state) {
    const poise::qp::QpInstance& inst = set->instances[i];
    i = (i + 1) % count;
    H = inst.H;
    g = inst.g;
    C = inst.C;
    d = inst.d;

    // solver.
    const auto t0 = Clock::now();
    const poise::qp::Result r = solver.Solve(H, g, C, d, &x);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(x.data());

    // floor: H = L L', x = -H^-1 g.
    const auto t2 = Clock::now();
    llt.compute(H);
    x_chol = llt.solve(g);
    const auto t3 = Clock::now();
    benchmark::DoNotOptimize(x_chol.data());

    const double solve = NanosecondsBetween(t0, t1) - clock_ns;
    solve_ns.push_back(solve);
    chol_ns.push_back(NanosecondsBetween(t2, t3) - clock_ns);
    state.SetIterationTime(solve * 1e-9);
    iterations += r.iterations;
    failures += r.status != poise::qp::Status::kSolved;
  }

  const double solve_med = Median(&solve_ns);
  const double chol_med = Median(&chol_ns);
  state.counters["solve_med_us"] = solve_med * 1e-3;
  state.counters["solve_p90_us"] = Quantile(&solve_ns, 0.9) * 1e-3;
  state.counters["solve_p99_us"] = Quantile(&solve_ns, 0.99) * 1e-3;
  state.counters["p99_over_med"] = Quantile(&solve_ns, 0.99) / solve_med;
  state.counters["solve_max_us"] = *std::max_element(solve_ns.begin(), solve_ns.end()) * 1e-3;
  state.counters["chol_med_us"] = chol_med * 1e-3;
  state.counters["ratio"] = solve_med / chol_med;
  state.counters["mean_iter"] = static_cast<double>(iterations) / solve_ns.size();
  state.counters["failures"] = static_cast<double>(failures);
}

}  // namespace

int main(int argc, char** argv) {
  // one benchmark per family and start mode; the families stay alive until the end of main.
  const std::string dir = QpDir();
  std::vector<poise::qp::QpInstanceSet> sets;
  for (const char* file : {"A-seed.txt", "A-track.txt", "B-seedW.txt", "B-track-fmax.txt"}) {
    const std::string path = dir + "/" + file;
    if (!fs::exists(path)) {
      std::fprintf(stderr, "qp_bench: %s not found, family skipped\n", path.c_str());
      continue;
    }
    sets.push_back(poise::qp::ReadQpInstanceFile(path));
  }
  for (const poise::qp::QpInstanceSet& set : sets) {
    const auto runs = static_cast<benchmark::IterationCount>(set.instances.size() * kPasses);
    for (const bool warm : {false, true}) {
      benchmark::RegisterBenchmark(("qp/" + set.name + (warm ? "/warm" : "/cold")).c_str(),
                                   BM_QpFamily, &set, warm)
          ->Iterations(runs)
          ->UseManualTime()
          ->Unit(benchmark::kMicrosecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// Solves every instance of the shared benchmark files and matches their certified optima;
// checks that malformed files raise errors naming the file.

#include "poise/qp/instance_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include "poise/qp/dense_qp.h"

namespace poise::qp {
namespace {

namespace fs = std::filesystem;

// the reference optima are KKT-certified to ~1e-15; the objective must match to this.
constexpr double kObjectiveRelTol = 1e-9;
// absolute constraint violation allowed: the solver's feasibility tolerance.
constexpr double kFeasTol = SolverOptions{}.feasibility_tol;

const char* const kFiles[] = {"A-seed.txt", "A-track.txt", "B-seedW.txt", "B-track-fmax.txt"};

std::string QpDir() {
  const char* env = std::getenv("POISE_SHARED");
  const std::string shared = env != nullptr && *env != '\0' ? env : POISE_SHARED_DIR;
  return shared + "/bench/qp";
}

double Objective(const QpInstance& inst, const Eigen::VectorXd& x) {
  return 0.5 * x.dot(inst.H * x) + inst.g.dot(x);
}

class QpInstanceFileTest : public ::testing::TestWithParam<bool> {};

TEST_P(QpInstanceFileTest, MatchesReferenceOptima) {
  const bool warm = GetParam();
  const std::string dir = QpDir();
  if (!fs::is_directory(dir)) {
    std::cout << "skipping: no benchmark instances at " << dir << " (set POISE_SHARED)\n";
    GTEST_SKIP() << "no benchmark instances at " << dir;
  }
  for (const char* file : kFiles) {
    const std::string path = dir + "/" + file;
    ASSERT_TRUE(fs::exists(path)) << path;
    const QpInstanceSet set = ReadQpInstanceFile(path);
    ASSERT_EQ(set.instances.size(), 480u) << path;
    SolverOptions opts;
    opts.warm_start = warm;
    DenseQpSolver solver(set.n, 0, set.m, opts);
    Eigen::VectorXd x(set.n);
    double max_dev = 0.0;
    double max_viol = 0.0;
    double max_dx = 0.0;
    long iterations = 0;
    for (const QpInstance& inst : set.instances) {
      const Result r = solver.Solve(inst.H, inst.g, inst.C, inst.d, &x);
      SCOPED_TRACE(::testing::Message() << path << " instance " << inst.index);
      ASSERT_EQ(r.status, Status::kSolved);
      const double scale = std::max(1.0, std::abs(inst.j_ref));
      const double dev = std::abs(Objective(inst, x) - inst.j_ref) / scale;
      EXPECT_LE(dev, kObjectiveRelTol);
      EXPECT_LE(std::abs(r.objective - inst.j_ref) / scale, kObjectiveRelTol);
      const double viol = std::max(0.0, -(inst.C * x - inst.d).minCoeff());
      EXPECT_LE(viol, kFeasTol);
      max_dev = std::max(max_dev, dev);
      max_viol = std::max(max_viol, viol);
      max_dx = std::max(max_dx, (x - inst.x_ref).lpNorm<Eigen::Infinity>());
      iterations += r.iterations;
    }
    std::printf(
        "%-13s %s: max |J - Jref| / |Jref| = %.2e, max violation = %.2e, "
        "max |x - xref| = %.2e, mean iterations %.2f\n",
        set.name.c_str(), warm ? "warm" : "cold", max_dev, max_viol, max_dx,
        static_cast<double>(iterations) / set.instances.size());
    RecordProperty(set.name + (warm ? "_warm" : "_cold") + "_max_rel_dev", std::to_string(max_dev));
  }
}

INSTANTIATE_TEST_SUITE_P(ColdAndWarm, QpInstanceFileTest, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& param) {
                           return param.param ? "Warm" : "Cold";
                         });

// writes text to a fresh temporary file (named by the process id, as tests run in parallel)
// and returns its path.
std::string WriteTemp(const std::string& name, const std::string& text) {
  const fs::path path =
      fs::temp_directory_path() / ("poise_qp_" + std::to_string(getpid()) + "_" + name + ".txt");
  std::ofstream(path) << text;
  return path.string();
}

// a valid file with one instance, n = 2, m = 1.
const char* const kValid =
    "# comment\n# comment\n# comment\n"
    "set tiny n 2 m 1 count 1 Qf 1 Qm 1 alpha 1\n"
    "instance 0 seq 3 step 4 mu 0.5 Jref -0.5\n"
    "1 0\n0 1\n"
    "-1 0\n"
    "0 1\n"
    "-5\n"
    "1 0\n";

TEST(QpInstanceFileReadTest, ReadsAValidFile) {
  const std::string path = WriteTemp("valid", kValid);
  const QpInstanceSet set = ReadQpInstanceFile(path);
  EXPECT_EQ(set.name, "tiny");
  EXPECT_EQ(set.n, 2);
  EXPECT_EQ(set.m, 1);
  ASSERT_EQ(set.instances.size(), 1u);
  const QpInstance& inst = set.instances[0];
  EXPECT_EQ(inst.index, 0);
  EXPECT_EQ(inst.seq, 3);
  EXPECT_EQ(inst.step, 4);
  EXPECT_EQ(inst.mu, 0.5);
  EXPECT_EQ(inst.j_ref, -0.5);
  EXPECT_EQ(inst.H, Eigen::Matrix2d::Identity());
  EXPECT_EQ(inst.g, Eigen::Vector2d(-1.0, 0.0));
  EXPECT_EQ(inst.C, Eigen::RowVector2d(0.0, 1.0));
  EXPECT_EQ(inst.d[0], -5.0);
  EXPECT_EQ(inst.x_ref, Eigen::Vector2d(1.0, 0.0));
  fs::remove(path);
}

// expects ReadQpInstanceFile to throw a message naming the file (and the line if given).
void ExpectMalformed(const std::string& name, const std::string& text, int line) {
  const std::string path = WriteTemp(name, text);
  try {
    ReadQpInstanceFile(path);
    ADD_FAILURE() << name << ": no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    if (line > 0) {
      EXPECT_NE(what.find(path + ":" + std::to_string(line) + ":"), std::string::npos) << what;
    }
  }
  fs::remove(path);
}

TEST(QpInstanceFileReadTest, MalformedFilesNameFileAndLine) {
  const std::string valid = kValid;
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = valid;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  ExpectMalformed("short_row", replace("0 1\n-5", "0\n-5"), 9);
  ExpectMalformed("long_row", replace("-1 0\n", "-1 0 3\n"), 8);
  ExpectMalformed("not_a_number", replace("1 0\n0 1\n", "1 x\n0 1\n"), 6);
  ExpectMalformed("missing_set", replace("set tiny", "sett tiny"), 4);
  ExpectMalformed("missing_key", replace(" m 1", ""), 4);
  ExpectMalformed("bad_header", replace("seq 3", "seq three"), 5);
  ExpectMalformed("truncated", valid.substr(0, valid.find("-5\n")), 9);
  ExpectMalformed("trailing", valid + "1 2\n", 12);
  ExpectMalformed("empty", "", 0);
}

TEST(QpInstanceFileReadTest, MissingFileIsNamed) {
  const std::string path = (fs::temp_directory_path() / "poise_qp_no_such_file.txt").string();
  try {
    ReadQpInstanceFile(path);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace poise::qp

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
#include "qp/controller_families.h"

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

// What solving every instance of a set in order (one solver, warm-started or not) gave.
struct SetSolved {
  double max_dev = 0.0;   // |J - Jref| / max(1, |Jref|)
  double max_viol = 0.0;  // max constraint violation
  double max_dx = 0.0;    // |x - xref|_inf
  double mean_iterations = 0.0;
  int with_active = 0;    // instances whose optimum has an active row
  int max_active = 0;
};

// Solves the set's instances in sequence, expecting each solved to its Jref (the objective
// the solver reports too) without violating a row beyond the feasibility tolerance.
SetSolved SolveEveryInstance(const QpInstanceSet& set, bool warm, const std::string& where) {
  SolverOptions opts;
  opts.warm_start = warm;
  DenseQpSolver solver(set.n, 0, set.m, opts);
  Eigen::VectorXd x(set.n);
  SetSolved out;
  long iterations = 0;
  for (const QpInstance& inst : set.instances) {
    const Result r = solver.Solve(inst.H, inst.g, inst.C, inst.d, &x);
    SCOPED_TRACE(::testing::Message() << where << " instance " << inst.index);
    EXPECT_EQ(r.status, Status::kSolved);
    if (r.status != Status::kSolved) break;
    const double scale = std::max(1.0, std::abs(inst.j_ref));
    const double dev = std::abs(Objective(inst, x) - inst.j_ref) / scale;
    EXPECT_LE(dev, kObjectiveRelTol);
    EXPECT_LE(std::abs(r.objective - inst.j_ref) / scale, kObjectiveRelTol);
    const double viol = std::max(0.0, -(inst.C * x - inst.d).minCoeff());
    EXPECT_LE(viol, kFeasTol);
    out.max_dev = std::max(out.max_dev, dev);
    out.max_viol = std::max(out.max_viol, viol);
    out.max_dx = std::max(out.max_dx, (x - inst.x_ref).lpNorm<Eigen::Infinity>());
    out.with_active += r.active_count > 0 ? 1 : 0;
    out.max_active = std::max(out.max_active, r.active_count);
    iterations += r.iterations;
  }
  out.mean_iterations = static_cast<double>(iterations) / set.instances.size();
  return out;
}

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
    const SetSolved s = SolveEveryInstance(set, warm, path);
    std::printf(
        "%-13s %s: max |J - Jref| / |Jref| = %.2e, max violation = %.2e, "
        "max |x - xref| = %.2e, mean iterations %.2f\n",
        set.name.c_str(), warm ? "warm" : "cold", s.max_dev, s.max_viol, s.max_dx,
        s.mean_iterations);
    RecordProperty(set.name + (warm ? "_warm" : "_cold") + "_max_rel_dev",
                   std::to_string(s.max_dev));
  }
}

// The controller's own QPs (bench/qp/controller, recorded by poise_qp_record from Dodo and
// TALOS during push recovery on two feet and on one): each family solves, cold and warm, to
// its certified optimum, every instance a QP of the shape its set line gives.
TEST_P(QpInstanceFileTest, ControllerFamiliesMatchTheirCertifiedOptima) {
  const bool warm = GetParam();
  const std::vector<QpInstanceSet> sets = testing::ReadControllerFamilies();
  EXPECT_EQ(sets.size(), 4u);
  for (const QpInstanceSet& set : sets) {
    EXPECT_EQ(set.instances.size(), 480u) << set.name;
    const SetSolved s = SolveEveryInstance(set, warm, set.name);
    // a family of the controller's QPs in which no row is ever active would time only the
    // unconstrained solve
    EXPECT_GT(s.with_active, 0) << set.name;
    std::printf("%-15s %s: max |J - Jref| / |Jref| = %.2e, %d of %zu with active rows "
                "(at most %d)\n",
                set.name.c_str(), warm ? "warm" : "cold", s.max_dev, s.with_active,
                set.instances.size(), s.max_active);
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

// Written and read back: the same doubles (17 digits round-trip), the comments and the
// set line's extras in place, and the file as a reader of the format expects it.
TEST(QpInstanceFileWriteTest, WhatIsWrittenReadsBackBitForBit) {
  QpInstanceSet set;
  set.name = "roundtrip";
  set.n = 3;
  set.m = 2;
  for (int k = 0; k < 2; ++k) {
    QpInstance inst;
    inst.index = k;
    inst.seq = 7;
    inst.step = k;
    inst.mu = 0.1 * (k + 1) + 1e-17;
    inst.j_ref = -1.0 / 3.0 - k;
    inst.H = Eigen::Matrix3d::Random() + 5.0 * Eigen::Matrix3d::Identity();
    inst.g = Eigen::Vector3d::Random() * 1e-300;  // tiny and huge magnitudes too
    inst.C = Eigen::MatrixXd::Random(2, 3) * 1e12;
    inst.d = Eigen::Vector2d(std::nextafter(1.0, 2.0), -0.0);
    inst.x_ref = Eigen::Vector3d(M_PI, -M_E, 1e300);
    set.instances.push_back(inst);
  }
  const std::string path = WriteTemp("written", "");
  WriteQpInstanceFile(path, set, {"first comment", "second"}, "robot dodo scenario push");
  const QpInstanceSet back = ReadQpInstanceFile(path);
  EXPECT_EQ(back.name, set.name);
  EXPECT_EQ(back.n, 3);
  EXPECT_EQ(back.m, 2);
  ASSERT_EQ(back.instances.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const QpInstance& a = set.instances[k];
    const QpInstance& b = back.instances[k];
    EXPECT_EQ(b.index, a.index);
    EXPECT_EQ(b.seq, a.seq);
    EXPECT_EQ(b.step, a.step);
    EXPECT_EQ(b.mu, a.mu);
    EXPECT_EQ(b.j_ref, a.j_ref);
    EXPECT_EQ(b.H, a.H);
    EXPECT_EQ(b.g, a.g);
    EXPECT_EQ(b.C, a.C);
    EXPECT_EQ(b.d, a.d);
    EXPECT_EQ(b.x_ref, a.x_ref);
  }
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "# first comment");
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  EXPECT_EQ(line, "set roundtrip n 3 m 2 count 2 robot dodo scenario push");
  fs::remove(path);
}

// A file that cannot be written, or not completely, is an error naming it; so is an
// instance of other shapes than the set's.
TEST(QpInstanceFileWriteTest, FailedWritesAndWrongShapesAreErrors) {
  QpInstanceSet set;
  set.name = "s";
  set.n = 2;
  set.m = 1;
  QpInstance inst;
  inst.H = Eigen::Matrix2d::Identity();
  inst.g = Eigen::Vector2d::Zero();
  inst.C = Eigen::RowVector2d(1.0, 0.0);
  inst.d = Eigen::VectorXd::Zero(1);
  inst.x_ref = Eigen::Vector2d::Zero();
  set.instances.assign(2000, inst);  // more than a stdio buffer: the write itself fails
  const auto expect_error = [&](const std::string& path, const std::string& needle) {
    try {
      WriteQpInstanceFile(path, set, {}, "");
      ADD_FAILURE() << path << ": no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error((fs::temp_directory_path() / "no_such_dir" / "x.txt").string(), "cannot open");
  if (fs::exists("/dev/full")) expect_error("/dev/full", "write failed");
  set.instances.resize(1);
  set.instances[0].C = Eigen::MatrixXd::Zero(2, 2);
  const std::string path = WriteTemp("shapes", "");
  expect_error(path, "shapes");
  fs::remove(path);
}

}  // namespace
}  // namespace poise::qp

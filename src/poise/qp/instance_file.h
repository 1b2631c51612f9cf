#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace poise::qp {

// One QP  minimize 0.5 x'Hx + g'x  subject to  C x >= d  from a benchmark instance file.
// Shapes: H n x n, g n, C m x n, d m, x_ref n (the KKT-certified optimum).
struct QpInstance {
  int index = 0;       // position in the file, from the header line
  int seq = 0;         // sequence the control step belongs to
  int step = 0;        // control step within the sequence
  double mu = 0.0;     // friction coefficient
  double j_ref = 0.0;  // 0.5 x_ref'H x_ref + g'x_ref
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd C;
  Eigen::VectorXd d;
  Eigen::VectorXd x_ref;
};

// All instances of one file, which share n (variables) and m (inequalities).
struct QpInstanceSet {
  std::string name;
  int n = 0;
  int m = 0;
  std::vector<QpInstance> instances;
};

// Reads a file in the text format of shared/bench/qp (README.md there): '#' comment lines, a
// line `set NAME n N m M count K ...`, then K times a line `instance k seq s step t mu MU
// Jref J` followed by H (n rows), g (one row), C (m rows), d (one row), x_ref (one row).
// Throws std::runtime_error naming the file and line if the file is missing or malformed.
QpInstanceSet ReadQpInstanceFile(const std::string& path);

// Writes `set` in that format: `comments` as '#' lines first, then the set line with
// `set_extras` ("key value ..." pairs, may be empty) after its count, then the instances,
// every number to 17 significant digits (reading the file back gives the same doubles).
// Throws std::runtime_error naming the file if it cannot be written completely, or if an
// instance's shapes are not the set's.
void WriteQpInstanceFile(const std::string& path, const QpInstanceSet& set,
                         const std::vector<std::string>& comments, const std::string& set_extras);

}  // namespace poise::qp

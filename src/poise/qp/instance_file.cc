#include "poise/qp/instance_file.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace poise::qp {
namespace {

// reads the file line by line, skipping blank and '#' lines, and reports errors as
// "path:line: message".
class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw std::runtime_error(path_ + ": cannot open file");
  }

  // next non-comment line into line_; false at the end of the file.
  bool Next() {
    while (std::getline(in_, line_)) {
      ++line_number_;
      const auto first = line_.find_first_not_of(" \t\r");
      if (first == std::string::npos || line_[first] == '#') continue;
      return true;
    }
    return false;
  }

  void NextOrFail(const std::string& what) {
    if (!Next()) Fail("unexpected end of file, expected " + what);
  }

  [[noreturn]] void Fail(const std::string& message) const {
    std::ostringstream os;
    os << path_ << ":" << line_number_ << ": " << message;
    throw std::runtime_error(os.str());
  }

  // parses exactly out->size() numbers from the current line.
  template <typename Row>
  void ParseRow(Row&& out, const std::string& what) const {
    const char* p = line_.c_str();
    for (Eigen::Index i = 0; i < out.size(); ++i) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(p, &end);
      if (end == p) {
        Fail(what + ": expected " + std::to_string(out.size()) + " numbers, found " +
             std::to_string(i));
      }
      if (errno == ERANGE) Fail(what + ": number out of range");
      out[i] = v;
      p = end;
    }
    while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
    if (*p != '\0') Fail(what + ": more than " + std::to_string(out.size()) + " numbers");
  }

  const std::string& line() const { return line_; }

 private:
  std::string path_;
  std::ifstream in_;
  std::string line_;
  int line_number_ = 0;
};

// parses "key value" pairs of a header line after its first word (the values of the keys
// asked for); a key missing or a value that does not parse is an error.
class HeaderLine {
 public:
  HeaderLine(const LineReader& reader, const std::string& keyword) : reader_(reader) {
    std::istringstream is(reader.line());
    std::string word;
    is >> word;
    if (word != keyword) reader.Fail("expected a line starting with '" + keyword + "'");
    while (is >> word) tokens_.push_back(word);
  }

  const std::string& Word(size_t i, const std::string& what) const {
    if (i >= tokens_.size()) reader_.Fail("missing " + what);
    return tokens_[i];
  }

  int IntWord(size_t i, const std::string& what) const {
    const std::string& v = Word(i, what);
    char* end = nullptr;
    const long value = std::strtol(v.c_str(), &end, 10);
    if (end == v.c_str() || *end != '\0') reader_.Fail(what + " is not an integer: " + v);
    return static_cast<int>(value);
  }

  std::string Value(const std::string& key) const {
    for (size_t i = 0; i + 1 < tokens_.size(); ++i) {
      if (tokens_[i] == key) return tokens_[i + 1];
    }
    reader_.Fail("missing '" + key + " <value>'");
  }

  int Int(const std::string& key) const {
    const std::string v = Value(key);
    char* end = nullptr;
    const long value = std::strtol(v.c_str(), &end, 10);
    if (end == v.c_str() || *end != '\0') reader_.Fail("'" + key + "' is not an integer: " + v);
    return static_cast<int>(value);
  }

  double Double(const std::string& key) const {
    const std::string v = Value(key);
    char* end = nullptr;
    const double value = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0') reader_.Fail("'" + key + "' is not a number: " + v);
    return value;
  }

 private:
  const LineReader& reader_;
  std::vector<std::string> tokens_;
};

}  // namespace

QpInstanceSet ReadQpInstanceFile(const std::string& path) {
  LineReader reader(path);
  QpInstanceSet set;

  // set NAME n N m M count K ...
  reader.NextOrFail("the 'set' line");
  const HeaderLine header(reader, "set");
  set.name = header.Word(0, "set name");
  set.n = header.Int("n");
  set.m = header.Int("m");
  const int count = header.Int("count");
  if (set.n <= 0 || set.m < 0 || count < 0) reader.Fail("n must be > 0, m and count >= 0");
  const int n = set.n;
  const int m = set.m;
  set.instances.reserve(count);

  // per instance: header, H, g, C, d, x_ref.
  for (int k = 0; k < count; ++k) {
    reader.NextOrFail("instance " + std::to_string(k));
    const HeaderLine ih(reader, "instance");
    QpInstance inst;
    inst.index = ih.IntWord(0, "instance index");
    inst.seq = ih.Int("seq");
    inst.step = ih.Int("step");
    inst.mu = ih.Double("mu");
    inst.j_ref = ih.Double("Jref");
    inst.H.resize(n, n);
    inst.g.resize(n);
    inst.C.resize(m, n);
    inst.d.resize(m);
    inst.x_ref.resize(n);
    for (int i = 0; i < n; ++i) {
      reader.NextOrFail("row " + std::to_string(i) + " of H");
      reader.ParseRow(inst.H.row(i), "row " + std::to_string(i) + " of H");
    }
    reader.NextOrFail("g");
    reader.ParseRow(inst.g, "g");
    for (int i = 0; i < m; ++i) {
      reader.NextOrFail("row " + std::to_string(i) + " of C");
      reader.ParseRow(inst.C.row(i), "row " + std::to_string(i) + " of C");
    }
    if (m > 0) {
      reader.NextOrFail("d");
      reader.ParseRow(inst.d, "d");
    }
    reader.NextOrFail("xref");
    reader.ParseRow(inst.x_ref, "xref");
    set.instances.push_back(std::move(inst));
  }
  if (reader.Next())
    reader.Fail("unexpected content after " + std::to_string(count) + " instances");
  return set;
}

}  // namespace poise::qp

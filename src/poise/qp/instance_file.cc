#include "poise/qp/instance_file.h"

#include <cerrno>
#include <cstdio>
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

// a row of numbers, space-separated, 17 significant digits (shortest round trip of a double
// is not guaranteed by fewer).
template <typename Row>
void WriteRow(std::FILE* f, const Row& row) {
  for (Eigen::Index i = 0; i < row.size(); ++i) {
    std::fprintf(f, i == 0 ? "%.17g" : " %.17g", static_cast<double>(row[i]));
  }
  std::fputc('\n', f);
}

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

void WriteQpInstanceFile(const std::string& path, const QpInstanceSet& set,
                         const std::vector<std::string>& comments,
                         const std::string& set_extras) {
  const int n = set.n;
  const int m = set.m;
  for (const QpInstance& inst : set.instances) {
    if (inst.H.rows() != n || inst.H.cols() != n || inst.g.size() != n || inst.C.rows() != m ||
        (m > 0 && inst.C.cols() != n) || inst.d.size() != m || inst.x_ref.size() != n) {
      throw std::runtime_error(path + ": instance " + std::to_string(inst.index) +
                               " does not have the set's shapes (n " + std::to_string(n) +
                               ", m " + std::to_string(m) + ")");
    }
  }
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(path + ": cannot open for writing");
  for (const std::string& c : comments) std::fprintf(f, "# %s\n", c.c_str());
  std::fprintf(f, "set %s n %d m %d count %zu%s%s\n", set.name.c_str(), n, m,
               set.instances.size(), set_extras.empty() ? "" : " ", set_extras.c_str());
  for (const QpInstance& inst : set.instances) {
    std::fprintf(f, "instance %d seq %d step %d mu %.17g Jref %.17g\n", inst.index, inst.seq,
                 inst.step, inst.mu, inst.j_ref);
    for (int i = 0; i < n; ++i) WriteRow(f, inst.H.row(i));
    WriteRow(f, inst.g);
    for (int i = 0; i < m; ++i) WriteRow(f, inst.C.row(i));
    if (m > 0) WriteRow(f, inst.d);
    WriteRow(f, inst.x_ref);
  }
  const bool write_failed = std::ferror(f) != 0;
  if (std::fclose(f) != 0 || write_failed) {
    throw std::runtime_error(path + ": write failed (disk full or not writable?)");
  }
}

}  // namespace poise::qp

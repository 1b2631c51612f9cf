#include "poise/study/study.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "poise/config/robot_config.h"
#include "poise/io/files.h"
#include "poise/math/push_bounds.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/faults.h"
#include "poise/sim/push_sweep.h"
#include "poise/sim/robot_presets.h"

namespace poise::study {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::string PoiseVersion() { return POISE_VERSION; }

namespace {

// The most searches a study may plan (a typo in a count is not a million-core job).
constexpr size_t kMaxSearches = 10'000'000;

[[noreturn]] void Fail(const std::string& path, const std::string& key, const std::string& why) {
  throw std::invalid_argument("study '" + path + "': " + key + ": " + why);
}

std::vector<std::string> StringList(const YAML::Node& n, const std::string& path, const std::string& key) {
  if (!n) Fail(path, key, "missing (a list)");
  std::vector<std::string> out;
  if (n.IsScalar()) return {n.as<std::string>()};
  if (!n.IsSequence() || n.size() == 0) Fail(path, key, "expected a non-empty list");
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) Fail(path, key + "[" + std::to_string(i) + "]", "expected a text");
    out.push_back(n[i].as<std::string>());
  }
  return out;
}

double Number(const YAML::Node& n, const std::string& path, const std::string& key) {
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) Fail(path, key, "must be finite");
    return v;
  } catch (const YAML::Exception&) {
    Fail(path, key, "expected a number");
  }
}

// FNV-1a, 64 bits: a study's identity in its journals (not a secret).
std::string Hash(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

// A robot config's path relative to the study file: the same wherever the folder is mounted.
std::string RobotRef(const Study& s, int robot) {
  return fs::path(s.robots[robot])
      .lexically_relative(fs::absolute(s.path).lexically_normal().parent_path())
      .string();
}

std::string Canonical(const Study& s) {
  std::string c = "poise study 1\nname " + s.name + "\n";
  for (size_t r = 0; r < s.robots.size(); ++r) c += "robot " + RobotRef(s, static_cast<int>(r)) + "\n";
  for (const std::string& p : s.presets) c += "preset " + p + "\n";
  for (const auto& f : s.faults) {
    c += "fault";
    for (const std::string& x : f) c += " " + x;
    c += "\n";
  }
  for (const sim::PushKind k : s.kinds) c += std::string("kind ") + sim::ToString(k) + "\n";
  for (const double d : s.durations) c += fmt::format("duration {:.17g}\n", d);
  c += fmt::format("directions {}\nsearch {:.17g} {:.17g} {:.17g}\n", s.directions,
                   s.search.step_fraction, s.search.resolution_fraction, s.search.max_factor);
  return c;
}

sim::Faults ParseFaultSet(const std::vector<std::string>& specs) {
  sim::Faults f;
  for (const std::string& s : specs) sim::ParseFault(s, &f);
  sim::ValidateFaults(f);
  return f;
}

std::string FaultText(const std::vector<std::string>& specs) {
  std::string t;
  for (const std::string& s : specs) t += (t.empty() ? "" : " ") + s;
  return t.empty() ? "none" : t;
}

std::string CsvQuoted(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string HeaderLine(const Study& study, const Shard& shard) {
  Json h;
  h["study"] = study.name;
  h["hash"] = study.hash;
  h["poise"] = PoiseVersion();
  h["shard"] = fmt::format("{}/{}", shard.index, shard.count);
  return h.dump();
}

}  // namespace

Study LoadStudy(const std::string& path) {
  const std::string text = io::ReadTextFile(path, "study file", io::kMaxInputBytes);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("study '" + path + "': malformed YAML: " + e.what());
  }
  if (!root.IsMap()) Fail(path, "(top level)", "expected a mapping of keys");
  static const char* const kKeys[] = {"name", "robots", "presets", "faults", "kinds",
                                      "durations", "directions", "search"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
      Fail(path, key, "unknown key (allowed: name, robots, presets, faults, kinds, durations, "
                      "directions, search)");
    }
  }
  Study s;
  s.path = path;
  s.name = root["name"] ? root["name"].as<std::string>() : fs::path(path).stem().string();
  if (s.name.empty() || s.name.find_first_of("/\n\"") != std::string::npos) {
    Fail(path, "name", "a name without '/', '\"' or line breaks");
  }
  const fs::path dir = fs::absolute(path).parent_path();
  for (const std::string& r : StringList(root["robots"], path, "robots")) {
    const fs::path p = fs::path(r).is_absolute() ? fs::path(r) : dir / r;
    s.robots.push_back(p.lexically_normal().string());
  }
  s.presets = StringList(root["presets"], path, "presets");
  if (const YAML::Node f = root["faults"]) {
    if (!f.IsSequence() || f.size() == 0) Fail(path, "faults", "expected a non-empty list of fault sets");
    for (size_t i = 0; i < f.size(); ++i) {
      const std::string key = "faults[" + std::to_string(i) + "]";
      std::vector<std::string> set;
      if (f[i].IsScalar() && f[i].as<std::string>() == "none") {
        // the nominal world
      } else if (f[i].IsScalar()) {
        set = {f[i].as<std::string>()};
      } else if (f[i].IsSequence()) {
        set = StringList(f[i], path, key);
      } else {
        Fail(path, key, "expected none, a fault NAME=VALUE or a list of them");
      }
      try {
        ParseFaultSet(set);
      } catch (const std::exception& e) {
        Fail(path, key, e.what());
      }
      s.faults.push_back(set);
    }
  } else {
    s.faults = {{}};
  }
  for (const std::string& k : root["kinds"] ? StringList(root["kinds"], path, "kinds")
                                            : std::vector<std::string>{"force"}) {
    if (k == "force") {
      s.kinds.push_back(sim::PushKind::kForce);
    } else if (k == "torque") {
      s.kinds.push_back(sim::PushKind::kTorque);
    } else {
      Fail(path, "kinds", "'" + k + "' is neither force nor torque");
    }
  }
  for (const std::string& d : StringList(root["durations"], path, "durations")) {
    try {
      s.durations.push_back(sim::ParseDuration(d));
    } catch (const std::exception& e) {
      Fail(path, "durations", e.what());
    }
  }
  if (root["directions"]) {
    const double n = Number(root["directions"], path, "directions");
    if (n != std::floor(n) || n < 1 || n > 360) Fail(path, "directions", "a whole number in [1, 360]");
    s.directions = static_cast<int>(n);
  }
  if (const YAML::Node q = root["search"]) {
    if (!q.IsMap()) Fail(path, "search", "expected {step, resolution, max_factor}");
    for (const auto& kv : q) {
      const std::string key = kv.first.as<std::string>();
      const double v = Number(kv.second, path, "search." + key);
      if (key == "step") {
        s.search.step_fraction = v;
      } else if (key == "resolution") {
        s.search.resolution_fraction = v;
      } else if (key == "max_factor") {
        s.search.max_factor = v;
      } else {
        Fail(path, "search." + key, "unknown key (allowed: step, resolution, max_factor)");
      }
    }
    if (!(s.search.step_fraction > 0) || !(s.search.resolution_fraction > 0) ||
        s.search.resolution_fraction > s.search.step_fraction || !(s.search.max_factor > 0) ||
        s.search.max_factor / s.search.step_fraction > 10000) {
      Fail(path, "search", "needs 0 < resolution <= step, max_factor > 0, max_factor / step <= 10000");
    }
  }
  // every robot loads and has every preset
  for (const std::string& r : s.robots) {
    try {
      const mujoco::Robot robot(config::LoadRobotConfig(r));
      for (const std::string& p : s.presets) sim::FindPreset(robot, p);
    } catch (const std::exception& e) {
      Fail(path, "robots", e.what());
    }
  }
  const size_t n = s.robots.size() * s.presets.size() * s.faults.size() * s.kinds.size() *
                   s.durations.size() * static_cast<size_t>(s.directions);
  if (n > kMaxSearches) Fail(path, "(top level)", fmt::format("{} searches; at most {}", n, kMaxSearches));
  s.hash = Hash(Canonical(s));
  return s;
}

std::vector<Search> Plan(const Study& s) {
  std::vector<Search> plan;
  for (int r = 0; r < static_cast<int>(s.robots.size()); ++r) {
    for (int p = 0; p < static_cast<int>(s.presets.size()); ++p) {
      for (int f = 0; f < static_cast<int>(s.faults.size()); ++f) {
        for (const sim::PushKind k : s.kinds) {
          for (const double d : s.durations) {
            for (int i = 0; i < s.directions; ++i) {
              Search x;
              x.id = static_cast<int>(plan.size());
              x.robot = r;
              x.preset = p;
              x.fault = f;
              x.kind = k;
              x.duration = d;
              x.direction = i;
              const double a = 2 * M_PI * i / s.directions;
              x.unit = Eigen::Vector3d(std::cos(a), std::sin(a), 0);
              plan.push_back(x);
            }
          }
        }
      }
    }
  }
  return plan;
}

Shard ParseShard(const std::string& text) {
  Shard s;
  char slash = 0;
  std::istringstream in(text);
  std::string rest;
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || (in >> rest) || s.count < 1 ||
      s.index < 0 || s.index >= s.count) {
    throw std::invalid_argument("--shard '" + text + "': expected i/N with 0 <= i < N");
  }
  return s;
}

std::vector<Search> ShardSearches(const std::vector<Search>& plan, const Shard& shard) {
  std::vector<Search> out;
  for (const Search& s : plan) {
    if (s.id % shard.count == shard.index) out.push_back(s);
  }
  return out;
}

std::string JournalPath(const std::string& dir, const Shard& shard) {
  return (fs::path(dir) / fmt::format("shard-{}-of-{}.jsonl", shard.index, shard.count)).string();
}

JournalLines ReadJournal(const std::string& path, const Study& study, const Shard& shard,
                         bool drop_cut_line) {
  JournalLines j;
  if (!fs::exists(path)) return j;
  const std::string text = io::ReadTextFile(path, "journal");
  size_t at = 0, complete = 0;
  bool first = true;
  while (at < text.size()) {
    const size_t end = text.find('\n', at);
    if (end == std::string::npos) break;  // cut short by a kill
    const std::string line = text.substr(at, end - at);
    Json parsed;
    try {
      parsed = Json::parse(line);
    } catch (const std::exception&) {
      throw std::runtime_error("journal '" + path + "': a line that is not JSON: " + line.substr(0, 80));
    }
    if (first) {
      const auto field = [&](const char* k) {
        return parsed.contains(k) && parsed[k].is_string() ? parsed[k].get<std::string>() : std::string("?");
      };
      const std::string want_shard = fmt::format("{}/{}", shard.index, shard.count);
      if (field("hash") != study.hash) {
        throw std::runtime_error("journal '" + path + "' is of another study (hash " + field("hash") +
                                 ", study '" + field("study") + "'; this one's is " + study.hash + ")");
      }
      if (field("poise") != PoiseVersion()) {
        throw std::runtime_error("journal '" + path + "' was written by poise " + field("poise") +
                                 ", this is " + PoiseVersion());
      }
      if (field("shard") != want_shard) {
        throw std::runtime_error("journal '" + path + "' is of shard " + field("shard") + ", not " + want_shard);
      }
      first = false;
    } else {
      if (!parsed.contains("id") || !parsed["id"].is_number_integer()) {
        throw std::runtime_error("journal '" + path + "': a line without a search id");
      }
      j.ids.push_back(parsed["id"].get<int>());
      j.lines.push_back(line);
    }
    at = end + 1;
    complete = at;
  }
  if (complete < text.size() && drop_cut_line) {
    // the last line was cut short: drop it, so that appending goes on from a whole line
    std::error_code ec;
    fs::resize_file(path, complete, ec);
    if (ec) throw io::FileError("cannot truncate journal '" + path + "': " + ec.message());
  }
  return j;
}

namespace {

// A journal file appended line by line, each line on storage before the call returns.
class JournalFile {
 public:
  explicit JournalFile(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw io::FileError("cannot open journal '" + path + "': " + std::strerror(errno));
  }
  ~JournalFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  JournalFile(const JournalFile&) = delete;
  JournalFile& operator=(const JournalFile&) = delete;
  void Append(const std::string& line) {
    const std::string text = line + "\n";
    size_t written = 0;
    while (written < text.size()) {
      const ssize_t n = ::write(fd_, text.data() + written, text.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw io::FileError("cannot write journal '" + path_ + "': " + std::strerror(errno));
      written += static_cast<size_t>(n);
    }
    if (::fsync(fd_) != 0) throw io::FileError("cannot sync journal '" + path_ + "': " + std::strerror(errno));
  }

 private:
  std::string path_;
  int fd_ = -1;
};

// A search's journal line: its id, the CSV row and the JSON of its result, and its wall time.
std::string ResultLine(const Study& study, const Search& s, const sim::PushLimitResult& r, double wall_s) {
  const std::string csv = sim::SweepCsv({r});
  const std::string row = csv.substr(csv.find('\n') + 1);
  Json j;
  j["id"] = s.id;
  j["robot_config"] = RobotRef(study, s.robot);
  j["fault"] = FaultText(study.faults[s.fault]);
  j["csv"] = fmt::format("{},{},{}", s.id, CsvQuoted(FaultText(study.faults[s.fault])),
                         row.substr(0, row.size() - 1));
  j["result"] = Json::parse(sim::ToJson(r));
  j["wall_s"] = wall_s;
  return j.dump();
}

}  // namespace

RunProgress RunShard(const Study& study, const Shard& shard, const std::string& dir, int workers,
                     const std::function<void(const RunProgress&)>& progress) {
  const std::vector<Search> mine = ShardSearches(Plan(study), shard);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw io::FileError("cannot create '" + dir + "': " + ec.message());
  const std::string path = JournalPath(dir, shard);
  const JournalLines done = ReadJournal(path, study, shard, true);
  // the journal is a prefix of the shard's plan
  for (size_t i = 0; i < done.ids.size(); ++i) {
    if (i >= mine.size() || done.ids[i] != mine[i].id) {
      throw std::runtime_error("journal '" + path + "': search " + std::to_string(done.ids[i]) +
                               " where the plan has " +
                               (i < mine.size() ? std::to_string(mine[i].id) : std::string("none")));
    }
  }
  const bool fresh = !fs::exists(path) || fs::file_size(path) == 0;
  JournalFile journal(path);
  if (fresh) journal.Append(HeaderLine(study, shard));
  RunProgress p;
  p.total = static_cast<int>(mine.size());
  p.done = p.resumed = static_cast<int>(done.ids.size());
  if (progress) progress(p);
  if (p.done == p.total) return p;

  // the robots this shard needs, loaded once (read-only to the workers)
  std::map<int, std::unique_ptr<mujoco::Robot>> robots;
  for (size_t i = done.ids.size(); i < mine.size(); ++i) {
    const int r = mine[i].robot;
    if (robots.count(r) == 0) {
      robots[r] = std::make_unique<mujoco::Robot>(config::LoadRobotConfig(study.robots[r]));
    }
  }
  std::vector<std::optional<std::string>> lines(mine.size());
  size_t next_write = done.ids.size();
  std::atomic<size_t> next_job{done.ids.size()};
  std::mutex mutex;
  std::exception_ptr failure;
  const auto work = [&]() {
    for (;;) {
      const size_t i = next_job.fetch_add(1);
      if (i >= mine.size()) return;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (failure) return;
      }
      try {
        const Search& s = mine[i];
        const mujoco::Robot& robot = *robots.at(s.robot);
        sim::PushTrial trial;
        trial.kind = s.kind;
        trial.direction = s.unit;
        trial.duration = s.duration;
        trial.faults = ParseFaultSet(study.faults[s.fault]);
        const auto start = std::chrono::steady_clock::now();
        const sim::PushLimitResult r =
            sim::MeasurePushLimit(robot, sim::FindPreset(robot, study.presets[s.preset]), trial, study.search);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const std::string line = ResultLine(study, s, r, wall);
        std::lock_guard<std::mutex> lock(mutex);
        lines[i] = line;
        // in plan order: the journal stays a prefix of the plan
        while (next_write < mine.size() && lines[next_write]) {
          journal.Append(*lines[next_write]);
          lines[next_write].reset();
          ++next_write;
          ++p.done;
          if (progress) progress(p);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        return;
      }
    }
  };
  int n = workers > 0 ? workers : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  n = std::min<int>(n, static_cast<int>(mine.size() - done.ids.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < n; ++t) threads.emplace_back(work);
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return p;
}

Merged Merge(const Study& study, const std::string& dir, int count) {
  if (count < 1) throw std::invalid_argument("--shards must be at least 1");
  const std::vector<Search> plan = Plan(study);
  std::vector<std::optional<std::string>> by_id(plan.size());
  for (int i = 0; i < count; ++i) {
    const Shard shard{i, count};
    const std::string path = JournalPath(dir, shard);
    if (!fs::exists(path)) throw std::runtime_error("journal '" + path + "' of shard " + fmt::format("{}/{}", i, count) + " is missing");
    const JournalLines j = ReadJournal(path, study, shard);
    for (size_t k = 0; k < j.ids.size(); ++k) {
      const int id = j.ids[k];
      if (id < 0 || id >= static_cast<int>(plan.size()) || id % count != i) {
        throw std::runtime_error(fmt::format("journal '{}' holds search {}, not one of shard {}/{}", path, id, i, count));
      }
      if (by_id[id]) throw std::runtime_error(fmt::format("journal '{}' holds search {} twice", path, id));
      by_id[id] = j.lines[k];
    }
    const size_t want = ShardSearches(plan, shard).size();
    if (j.ids.size() != want) {
      throw std::runtime_error(fmt::format("journal '{}' is incomplete: {} of its shard's {} searches finished",
                                           path, j.ids.size(), want));
    }
  }
  Merged m;
  m.searches = static_cast<int>(plan.size());
  m.csv = "id,fault," + sim::SweepCsv({}).substr(0);
  Json results = Json::array();
  for (const auto& line : by_id) {
    const Json j = Json::parse(*line);
    m.csv += j["csv"].get<std::string>() + "\n";
    Json r;
    r["id"] = j["id"];
    r["robot_config"] = j["robot_config"];
    r["fault"] = j["fault"];
    r["result"] = j["result"];
    results.push_back(r);
  }
  Json out;
  out["study"] = study.name;
  out["hash"] = study.hash;
  out["poise"] = PoiseVersion();
  out["searches"] = m.searches;
  out["results"] = results;
  m.json = out.dump(2) + "\n";
  return m;
}

std::vector<ShardStatus> Status(const Study& study, const std::string& dir, int count) {
  if (count < 1) throw std::invalid_argument("--shards must be at least 1");
  const std::vector<Search> plan = Plan(study);
  std::vector<ShardStatus> out;
  for (int i = 0; i < count; ++i) {
    ShardStatus s;
    s.shard = {i, count};
    s.total = static_cast<int>(ShardSearches(plan, s.shard).size());
    const std::string path = JournalPath(dir, s.shard);
    s.exists = fs::exists(path);
    if (s.exists) {
      const JournalLines j = ReadJournal(path, study, s.shard);
      s.done = static_cast<int>(j.ids.size());
      for (const std::string& l : j.lines) s.wall_s += Json::parse(l).value("wall_s", 0.0);
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace poise::study

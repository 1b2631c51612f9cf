#pragma once
// Robustness studies past one machine: a study file (robots x presets x faults x push kinds
// x durations x directions, and the search's settings) expands into a deterministic list of
// push-limit searches, the unit of work, which shards run apart (on cluster nodes, in a
// job array) and journal as they finish, so that a killed shard resumes where it stopped;
// a merge puts the shards' journals together into what one unsharded run writes.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/sim/push.h"
#include "poise/sim/push_limit.h"

namespace poise::study {

// What poise a journal was written by: its version and the commit it was built from. A
// journal of another is refused (its numbers may differ).
std::string PoiseVersion();

struct Study {
  std::string path;  // the study file
  std::string name;
  std::vector<std::string> robots;                 // robot configs, resolved paths
  std::vector<std::string> presets;                // preset names (each robot must have them)
  std::vector<std::vector<std::string>> faults;    // fault sets, each NAME=VALUE specs ({}: none)
  std::vector<sim::PushKind> kinds;                // force and/or torque
  std::vector<double> durations;                   // s (math::kSustained: sustained)
  int directions = 16;                             // around the circle, from +x towards +y
  sim::PushLimitOptions search;                    // step, resolution, max factor
  std::string hash;  // of the study's content as parsed (not of the file's spelling)
};

// Reads and checks a study file (YAML):
//
//   name: robustness
//   robots: [../models/dodo/dodo.yaml]      # relative to the study file
//   presets: [qp, qp-step]
//   faults: [none, [mass-scale=1.2], [delay=5, joint-noise=0.002]]
//   kinds: [force]                          # force, torque (about a horizontal axis)
//   durations: [0.1, 1, sustained]
//   directions: 8
//   search: {step: 0.05, resolution: 0.01, max_factor: 3}
//
// Throws std::invalid_argument naming the file and the key for an unknown or missing key,
// a bad value, an unknown fault, preset or a robot config that does not load.
Study LoadStudy(const std::string& path);

// One push-limit search of a study: its id (its place in the plan) and what it measures.
struct Search {
  int id = 0;
  int robot = 0;   // index into Study::robots
  int preset = 0;  // into Study::presets
  int fault = 0;   // into Study::faults
  sim::PushKind kind = sim::PushKind::kForce;
  double duration = 0.1;
  int direction = 0;  // 0 .. directions - 1: the angle 360 deg x direction / directions
  Eigen::Vector3d unit = Eigen::Vector3d::UnitX();  // the push's direction (a torque's axis)
};

// The study's searches in a fixed order: robot, preset, fault, kind, duration, direction
// (the last varying fastest); id = index.
std::vector<Search> Plan(const Study& study);

// A shard i of N runs the searches with id % N == i.
struct Shard {
  int index = 0;
  int count = 1;
};
// "i/N" with 0 <= i < N. Throws std::invalid_argument naming the text.
Shard ParseShard(const std::string& text);
// The searches of a shard, in plan order.
std::vector<Search> ShardSearches(const std::vector<Search>& plan, const Shard& shard);

// A shard's journal: a first line naming the study (its hash), poise's version and the
// shard; then one line per finished search, in the shard's plan order, each flushed to the
// file's storage before the next search's result is written.
std::string JournalPath(const std::string& dir, const Shard& shard);

// What a journal holds: the searches finished, as written (one JSON object per line).
struct JournalLines {
  std::vector<std::string> lines;  // each a finished search's line, in order
  std::vector<int> ids;            // their search ids
};

// Reads the journal at path (missing: empty) for this study and shard. A journal of another
// study, poise version or shard is refused (std::runtime_error naming the mismatch); a last
// line cut short by a kill is not read (and with drop_cut_line, cut off the file, so that
// appending goes on from a whole line).
JournalLines ReadJournal(const std::string& path, const Study& study, const Shard& shard,
                         bool drop_cut_line = false);

struct RunProgress {
  int done = 0;       // of the shard's searches, finished (journal included)
  int total = 0;
  int resumed = 0;    // of them, found in the journal at the start
};

// Runs the shard's searches that its journal in dir lacks, `workers` at a time (0: all
// cores), appending each to the journal in plan order as it is known. progress after each.
RunProgress RunShard(const Study& study, const Shard& shard, const std::string& dir, int workers,
                     const std::function<void(const RunProgress&)>& progress = {});

// The merged results, as one unsharded run writes them: CSV (a header, one row per search
// in plan order) and JSON (the study, then the results in plan order).
struct Merged {
  std::string csv, json;
  int searches = 0;
};
// Reads the journals of shards 0..count-1 in dir. Throws std::runtime_error naming the
// journal when one is missing, of another study or version, incomplete (a search of its
// shard not finished), or holds a search twice or one of another shard.
Merged Merge(const Study& study, const std::string& dir, int count);

// Progress across the journals of `count` shards in dir: per shard the searches finished of
// its total, and the mean wall time per finished search, for an estimate of the time left.
struct ShardStatus {
  Shard shard;
  int done = 0, total = 0;
  bool exists = false;
  double wall_s = 0;  // summed wall time of the finished searches (as journaled)
};
std::vector<ShardStatus> Status(const Study& study, const std::string& dir, int count);

}  // namespace poise::study

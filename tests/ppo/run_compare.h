// Comparing two run folders bit for bit except the wall-clock figures (tests only): the kill -9
// test (tests/ppo/kill_test.cc) and the signal tests (tests/cli/signal_test.cc).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/config.h"
#include "ppo/checkpoint.h"

namespace sa::ppo::testing {

namespace fs = std::filesystem;

inline std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// run/wall_s, run/rollout_s, run/learn_s, run/eval_s, ...: wall-clock seconds.
inline bool IsTimerRecord(const std::string& name) {
  return name.rfind("run/", 0) == 0 && name.size() > 2 && name.compare(name.size() - 2, 2, "_s") == 0;
}

// The wall-clock records of a checkpoint differ between any two runs; everything else must not.
inline std::string CheckpointWithoutTimers(const fs::path& p) {
  const CheckpointData d = CheckpointData::Read(p.string());
  CheckpointData kept;
  for (const auto& [name, r] : d.records()) {
    if (IsTimerRecord(name)) continue;
    if (r.type == 1) kept.Put(name, r.f64);
    if (r.type == 2) kept.Put(name, r.u64);
    if (r.type == 3) kept.PutString(name, r.bytes);
  }
  return kept.Serialize();
}

// progress.csv without columns 2 and 3 (time/fps, time/time_elapsed); a torn (newline-less) end
// is kept visible.
inline std::string ProgressWithoutTimers(const fs::path& p) {
  const std::string text = ReadText(p);
  std::string out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    for (size_t i = 0; i < cells.size(); ++i)
      if (i != 2 && i != 3) out += cells[i] + ",";
    out += "\n";
  }
  if (!text.empty() && text.back() != '\n') out += "<torn>";
  return out;
}

// summary.json without its timers (every key ending in _s: wall_s, steps_per_s, comm_s, ...)
// and the checkpoint paths (the run folders differ).
inline std::string SummaryWithoutTimers(const fs::path& p) {
  std::istringstream in(ReadText(p));
  std::string line, out;
  while (std::getline(in, line)) {
    const size_t colon = line.find("\":");
    if (colon != std::string::npos) {
      const std::string key = line.substr(0, colon);
      if ((key.size() > 2 && key.compare(key.size() - 2, 2, "_s") == 0) ||
          key.find("\"last_checkpoint") != std::string::npos ||
          key.find("\"best_checkpoint") != std::string::npos)
        continue;
    }
    out += line + "\n";
  }
  return out;
}

inline std::vector<std::string> Temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (IsAtomicWriteTemporary(e.path().filename().string())) out.push_back(e.path().string());
  return out;
}

}  // namespace sa::ppo::testing

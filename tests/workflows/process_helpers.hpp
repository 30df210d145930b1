#pragma once
// Running the test driver (the wvbi command line plus the echo stage) as a real process, and
// reading what a run left in its store and lock file.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include "lock_file_view.hpp"
#include "run_command.hpp"
#include "spawn_process.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace wvbi::test {

inline std::string driver() { return WVBI_TEST_DRIVER; }

// Starts the driver in the background (its output to `log`, its journal to `journal`); returns
// its pid.
inline pid_t spawn_driver(const std::vector<std::string>& args, const std::string& log,
                          const std::string& journal) {
  std::vector<std::string> argv = {driver()};
  argv.insert(argv.end(), args.begin(), args.end());
  return spawn_logged(argv, log, {"WVBI_TEST_JOURNAL=" + journal});
}

// text parameter of every complete store entry -> its output SHA-256.
inline std::map<std::string, std::string> store_entries(const std::filesystem::path& store) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  if (!std::filesystem::exists(store / "objects", ec)) return out;
  for (const auto& fan : std::filesystem::directory_iterator(store / "objects"))
    for (const auto& e : std::filesystem::directory_iterator(fan.path())) {
      const auto m = e.path() / "manifest.yaml";
      if (!std::filesystem::exists(m, ec)) continue;
      const YAML::Node n = YAML::LoadFile(m.string());
      out[n["params"]["text"].as<std::string>()] = n["output"]["sha256"].as<std::string>();
    }
  return out;
}

inline std::set<std::string> read_lines(const std::filesystem::path& f) {
  std::set<std::string> s;
  std::FILE* p = std::fopen(f.c_str(), "r");
  if (!p) return s;
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) {
    std::string l = buf.data();
    while (!l.empty() && l.back() == '\n') l.pop_back();
    s.insert(l);
  }
  std::fclose(p);
  return s;
}

// The sweep used by the process tests: a base task, 3 x 2 dependent tasks and a per-angle step.
inline std::string sweep_yaml(double sleep_s) {
  return "pipeline: procs\nseed: 99\nmatrix:\n  beta_deg: [30, 60, 90]\n  record: [0, 1]\n"
         "steps:\n  bridge: {kind: echo, text: deck, sleep_s: " + std::to_string(sleep_s) +
         "}\n  wind: {kind: echo, text: \"w-${beta_deg}-${record}\", value: $beta_deg, sleep_s: " +
         std::to_string(sleep_s) + ", inputs: [{from: bridge}]}\n"
         "  peak: {kind: echo, text: \"p-${beta_deg}\", sleep_s: " + std::to_string(sleep_s) +
         ", inputs: [{from: wind}]}\n";
}

}  // namespace wvbi::test

#pragma once
// The documented keys of a stage kind: the `| key | ... | default | ...` tables of the doc page
// whose title names `kind: <kind>` (docs/*.md). Used by test_task_keys.cpp.

#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace wvbi::test {

struct DocKey {
  std::string key;            // dotted path, e.g. "profile.z0_m"
  std::vector<std::string> tokens;  // backticked words of the row (candidate values)
  std::string default_cell;   // the row's default, as written
  std::string where;          // file:line
};

inline std::vector<std::string> split_row(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool code = false;
  for (std::size_t i = 1; i < line.size(); ++i) {  // skip the leading '|'
    const char c = line[i];
    if (c == '`') code = !code;
    if (c == '|' && !code && (i == 0 || line[i - 1] != '\\')) {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  for (auto& s : cells) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    s = b == std::string::npos ? "" : s.substr(b, e - b + 1);
  }
  return cells;
}

inline std::vector<std::string> backticked(const std::string& text) {
  std::vector<std::string> out;
  static const std::regex re("`([^`]+)`");
  for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it)
    out.push_back((*it)[1].str());
  return out;
}

// The doc page of `kind`: the docs/*.md whose first heading contains "`kind: <kind>`".
inline std::optional<std::filesystem::path> doc_of_kind(const std::filesystem::path& docs,
                                                        const std::string& kind) {
  for (const auto& e : std::filesystem::directory_iterator(docs)) {
    if (e.path().extension() != ".md") continue;
    std::ifstream in(e.path());
    std::string first;
    std::getline(in, first);
    if (first.rfind("# ", 0) == 0 && first.find("`kind: " + kind + "`") != std::string::npos)
      return e.path();
  }
  return std::nullopt;
}

// Every key row of every table whose header's first cell is `key` and which has a `default`
// column.
inline std::vector<DocKey> documented_keys(const std::filesystem::path& doc) {
  std::vector<DocKey> keys;
  std::ifstream in(doc);
  std::string line;
  int default_col = -1;
  bool in_table = false;
  // Dotted paths; `name[]` stands for an element of the list `name` (e.g. `sections[].B_m`).
  static const std::regex key_re(
      "^[A-Za-z_][A-Za-z0-9_]*(\\[\\])?(\\.[A-Za-z_][A-Za-z0-9_]*(\\[\\])?)*$");
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.rfind("|", 0) != 0) {
      in_table = false;
      continue;
    }
    const auto cells = split_row(line);
    if (!in_table) {
      in_table = true;
      default_col = -1;
      if (cells.empty() || cells[0] != "key") {
        default_col = -2;  // not a key table
        continue;
      }
      for (std::size_t c = 0; c < cells.size(); ++c)
        if (cells[c] == "default") default_col = static_cast<int>(c);
      continue;
    }
    if (default_col < 0 || cells.empty() || cells[0].find("---") != std::string::npos) continue;
    std::vector<std::string> tokens;
    for (const auto& c : cells)
      for (const auto& t : backticked(c)) tokens.push_back(t);
    const std::string def =
        static_cast<std::size_t>(default_col) < cells.size() ? cells[static_cast<std::size_t>(default_col)] : "";
    for (const auto& k : backticked(cells[0]))
      if (std::regex_match(k, key_re))
        keys.push_back({k, tokens, def, doc.filename().string() + ":" + std::to_string(n)});
  }
  return keys;
}

}  // namespace wvbi::test

#pragma once
// The echo stage's journal (WVBI_TEST_JOURNAL, test_stages.hpp): which tasks ran.
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "pipeline_fixture.hpp"

namespace wvbi::test {

// The texts of the echo tasks that ran, one per start.
inline std::multiset<std::string> journal_lines(const std::filesystem::path& journal) {
  std::multiset<std::string> out;
  std::istringstream in(slurp(journal));
  for (std::string l; std::getline(in, l);) out.insert(l);
  return out;
}

}  // namespace wvbi::test

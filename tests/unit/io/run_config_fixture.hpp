#pragma once
// The fixture of the read_run_config tests: a small valid deck as sections that a test edits,
// temporary deck files, and the message of the Error a deck raises.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "polydem/core/error.hpp"
#include "polydem/io/run_config.hpp"

namespace polydem::io::test {

using Sections = std::vector<std::pair<std::string, std::string>>;

/// A small valid deck, as (header, body) sections.
inline const Sections kMinimal = {
    {"[materials.granite]", "density = 2600.0\nshear_modulus = 2.0e10\npoisson = 0.25\nfriction = 0.6\n"
                            "restitution = 0.5\n"},
    {"[shapes.cube]", "kind = \"box\"\nsize = [0.02, 0.02, 0.02]\nradius = 0.001\n"},
    {"[[particles]]", "shape = \"cube\"\nmaterial = \"granite\"\nposition = [0.1, 0.1, 0.1]\n"},
    {"[domain]", "lo = [0.0, 0.0, 0.0]\nhi = [0.2, 0.2, 0.4]\n"},
    {"[time]", "dt = 1.0e-6\nend = 0.5\n"},
};

/// Edits to kMinimal: {header, body} replaces the section's body (appends a new section if there is
/// none; an empty body removes it); {"+header", lines} appends lines to the section.
inline std::string make_deck(const Sections &edits) {
  Sections sections = kMinimal;
  for (const auto &[h, body] : edits) {
    const bool append = h[0] == '+';
    const std::string header = append ? h.substr(1) : h;
    auto it = std::find_if(sections.begin(), sections.end(), [&](const auto &s) { return s.first == header; });
    if (it == sections.end())
      sections.emplace_back(header, body);
    else if (append)
      it->second += body + "\n";
    else if (body.empty())
      sections.erase(it);
    else
      it->second = body;
  }
  std::string text = "# test deck\n";
  for (const auto &[h, body] : sections) text += h + "\n" + body + (body.ends_with('\n') ? "\n" : "\n\n");
  return text;
}

/// 1-based line of the first line containing `needle`, 0 if none.
inline int line_of(const std::string &text, const std::string &needle) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  return 0;
}

inline std::string escape(const std::string &s) {
  return std::regex_replace(s, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)");
}

class RunConfigTest : public ::testing::Test {
protected:
  std::string write(const std::string &text) {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    const auto path = std::filesystem::temp_directory_path() /
                      ("polydem_run_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" + name +
                       "_" + std::to_string(files_.size()) + ".toml");
    std::ofstream(path) << text;
    files_.push_back(path);
    return path.string();
  }
  void TearDown() override {
    for (const auto &f : files_) std::filesystem::remove(f);
  }
  /// The message of the Error thrown by reading the deck, or "" if none.
  static std::string error_of(const std::string &file, const std::vector<std::string> &overrides = {}) {
    try {
      read_run_config(file, overrides);
    } catch (const Error &e) {
      return e.what();
    }
    return "";
  }
  std::vector<std::filesystem::path> files_;
};

} // namespace polydem::io::test

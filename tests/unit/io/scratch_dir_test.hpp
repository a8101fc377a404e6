#pragma once
// A gtest fixture with a fresh scratch directory per test (named after the suite, the test and the
// process id, removed afterwards), and error_of() for checking error messages.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "polydem/core/error.hpp"

namespace polydem::test {

class ScratchDirTest : public ::testing::Test {
protected:
  void SetUp() override {
    const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("polydem_") + info->test_suite_name() + "_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string file(const std::string &name) const { return (dir_ / name).string(); }
  /// The message of the Error thrown by f, or "" if none.
  template <class F> static std::string error_of(F f) {
    try {
      f();
    } catch (const Error &e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

} // namespace polydem::test

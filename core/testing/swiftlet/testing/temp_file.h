// Parser-test helpers: a file under GoogleTest's temporary directory, and the error a file loader
// gives for it.
#pragma once

#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace swiftlet::testing {

inline std::string write_temp_file(const std::string& name, const std::string& body) {
  std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << body;
  return path;
}

// Writes `body` to a temporary file, hands its path to `load`, and returns the message of the
// std::runtime_error it throws ("no error" when it accepts the file).
template <typename Load>
std::string load_error(const std::string& name, const std::string& body, Load&& load) {
  try {
    load(write_temp_file(name, body));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace swiftlet::testing

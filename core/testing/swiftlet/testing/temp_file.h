// Writes a file under GoogleTest's temporary directory for a parser test and returns its path.
#pragma once

#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace swiftlet::testing {

inline std::string write_temp_file(const std::string& name, const std::string& body) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << body;
  return path;
}

}  // namespace swiftlet::testing

// For harnesses of loaders that take a path: writes each input into one temporary file per
// fuzzing process (mode 0600, as the key file wants) and returns its path, empty on failure.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace swiftlet::fuzz {

inline std::string input_as_file(const std::uint8_t* data, std::size_t size) {
  static const std::string path = [] {
    char name[] = "/tmp/swiftlet-fuzz-XXXXXX";
    const int fd = mkstemp(name);  // created 0600
    if (fd < 0) return std::string();
    close(fd);
    return std::string(name);
  }();
  if (path.empty()) return path;
  const int fd = open(path.c_str(), O_WRONLY | O_TRUNC);
  if (fd < 0) return {};
  const bool written = write(fd, data, size) == static_cast<ssize_t>(size);
  close(fd);
  return written ? path : std::string();
}

}  // namespace swiftlet::fuzz

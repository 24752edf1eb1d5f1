// For harnesses of loaders that take a path: writes each input into one temporary file per
// fuzzing process (mode 0600, as the key file wants) and returns its path, empty on failure.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace swiftlet::fuzz {

// One temporary file per fuzzing process, removed when the process exits.
struct InputFile {
  std::string path;
  InputFile() {
    char name[] = "/tmp/swiftlet-fuzz-XXXXXX";
    const int fd = mkstemp(name);  // created 0600
    if (fd >= 0) {
      close(fd);
      path = name;
    }
  }
  ~InputFile() {
    if (!path.empty()) unlink(path.c_str());
  }
};

inline std::string input_as_file(const std::uint8_t* data, std::size_t size) {
  static const InputFile file;
  if (file.path.empty()) return {};
  const int fd = open(file.path.c_str(), O_WRONLY | O_TRUNC);
  if (fd < 0) return {};
  const bool written = write(fd, data, size) == static_cast<ssize_t>(size);
  close(fd);
  return written ? file.path : std::string();
}

}  // namespace swiftlet::fuzz

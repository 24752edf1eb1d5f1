#include "key_file.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "swiftlet/link/pairing.h"

namespace swiftlet::ports {

namespace {

bool create_key(const std::string& path, LinkKey& key, std::string& error) {
  std::ifstream random("/dev/urandom", std::ios::binary);
  if (!random.read(reinterpret_cast<char*>(key.data()), static_cast<std::streamsize>(key.size()))) {
    error = "cannot read /dev/urandom";
    return false;
  }
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) {
    std::filesystem::create_directories(parent, ec);
    chmod(parent.c_str(), 0700);
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    error = path + ": cannot create: " + std::strerror(errno);
    return false;
  }
  char hex[65];
  link::key_to_hex(key, hex);
  hex[64] = '\n';
  const bool ok = ::write(fd, hex, sizeof hex) == static_cast<ssize_t>(sizeof hex);
  ::close(fd);
  if (!ok) error = path + ": cannot write";
  return ok;
}
}  // namespace

std::uint64_t host_counter_start() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  const auto us = static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000ull +
                  static_cast<std::uint64_t>(ts.tv_nsec) / 1000ull;
  return us * 1024ull;
}

std::uint32_t random_link_id() {
  std::random_device rd;
  std::uint32_t s = 0;
  while (s == 0) s = static_cast<std::uint32_t>(rd());
  return s;
}

std::string default_key_path() {
  if (const char* k = std::getenv("SWIFTLET_KEY")) return k;
  if (const char* x = std::getenv("XDG_CONFIG_HOME")) return std::string(x) + "/swiftlet/link.key";
  const char* home = std::getenv("HOME");
  return std::string(home != nullptr ? home : ".") + "/.config/swiftlet/link.key";
}

bool load_key(const std::string& given_path, bool create, LinkKey& key, std::string& error) {
  const std::string path = given_path.empty() ? default_key_path() : given_path;
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT && create) return create_key(path, key, error);
    error = path + ": " + std::strerror(errno) +
            (create ? ""
                    : " (`swiftlet sim` creates it on first run; for a real drone, copy its paired "
                      "key here)");
    return false;
  }
  if ((st.st_mode & 077) != 0) {
    error = path +
            ": readable by group or others; chmod 600 it (anyone who reads it can fly the drone)";
    return false;
  }
  // The first line, read no further than a key line can be (a stray huge file costs nothing).
  std::ifstream in(path, std::ios::binary);
  char head[66];
  in.read(head, sizeof head);
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got == 0) {
    error = path + ": cannot read";
    return false;
  }
  std::string text(head, got);
  text = text.substr(0, text.find('\n'));
  if (text.size() != 64) {
    error = path + ": expected 64 hex characters (32 bytes)";
    return false;
  }
  if (!link::parse_key_hex(text.data(), text.size(), key)) {
    error = path + ": not hexadecimal";
    return false;
  }
  return true;
}

}  // namespace swiftlet::ports

#include "swiftlet/ground/static_files.h"

#include <array>
#include <utility>

namespace swiftlet::ground {

namespace {

constexpr std::size_t kMaxTarget = 1024;

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

Resolution refuse(TargetError e) {
  Resolution r;
  r.error = e;
  return r;
}

}  // namespace

const char* to_string(TargetError e) {
  switch (e) {
    case TargetError::kNotAbsolute:
      return "request target is not an absolute path";
    case TargetError::kBadEscape:
      return "malformed percent-escape";
    case TargetError::kForbidden:
      return "path leaves the web root or holds forbidden bytes";
    case TargetError::kTooLong:
      return "request target too long";
  }
  return "?";
}

std::string content_type_for(std::string_view path) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 10> kTypes{{
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".ico", "image/x-icon"},
      {".txt", "text/plain; charset=utf-8"},
  }};
  for (const auto& [ext, type] : kTypes) {
    if (path.size() >= ext.size() && path.substr(path.size() - ext.size()) == ext)
      return std::string(type);
  }
  return "application/octet-stream";
}

Resolution resolve_static_target(std::string_view target) {
  if (target.size() > kMaxTarget) return refuse(TargetError::kTooLong);
  const std::size_t end = target.find_first_of("?#");
  if (end != std::string_view::npos) target = target.substr(0, end);
  if (target.empty() || target.front() != '/') return refuse(TargetError::kNotAbsolute);

  // Decode, segment by segment, so an escaped '/' cannot join two segments into "..".
  std::string path;
  std::string segment;
  auto finish_segment = [&]() -> bool {
    if (segment.empty()) return true;  // "//" collapses
    if (segment == "." || segment == "..") return false;
    if (!path.empty()) path += '/';
    path += segment;
    segment.clear();
    return true;
  };
  for (std::size_t i = 1; i < target.size(); ++i) {
    char c = target[i];
    if (c == '/') {
      if (!finish_segment()) return refuse(TargetError::kForbidden);
      continue;
    }
    if (c == '%') {
      if (i + 2 >= target.size()) return refuse(TargetError::kBadEscape);
      const int hi = hex_value(target[i + 1]), lo = hex_value(target[i + 2]);
      if (hi < 0 || lo < 0) return refuse(TargetError::kBadEscape);
      c = static_cast<char>(hi * 16 + lo);
      i += 2;
      if (c == '/') return refuse(TargetError::kForbidden);
    }
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f || c == '\\') return refuse(TargetError::kForbidden);
    segment += c;
  }
  const bool folder = target.back() == '/';
  if (!finish_segment()) return refuse(TargetError::kForbidden);
  if (path.empty() || folder) path += path.empty() ? "index.html" : "/index.html";
  Resolution r;
  r.file = ResolvedFile{path, content_type_for(path)};
  return r;
}

}  // namespace swiftlet::ground

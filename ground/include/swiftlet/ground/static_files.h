// Maps an HTTP request target to a file under the ground station's web root, refusing anything
// that could leave it: percent-escapes are decoded first (so "%2e%2e" is ".."), then any ".."
// or "." segment, a backslash, a NUL or other control byte, or a malformed escape is refused.
// The query string and fragment are ignored; "/" and folders map to index.html. Pure string
// work, no file system access: the server opens what this returns.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace swiftlet::ground {

enum class TargetError {
  kNotAbsolute,  // does not start with '/'
  kBadEscape,    // '%' not followed by two hex digits
  kForbidden,    // "..", ".", backslash, control bytes, or an escaped '/'
  kTooLong,
};
const char* to_string(TargetError e);

struct ResolvedFile {
  std::string relative_path;  // below the web root, '/'-separated, never empty
  std::string content_type;
};

// Either the file to serve or why the target was refused (the server answers 400/404).
struct Resolution {
  std::optional<ResolvedFile> file;
  TargetError error = TargetError::kForbidden;
};

Resolution resolve_static_target(std::string_view target);

// The Content-Type for a file name, by extension (application/octet-stream if unknown).
std::string content_type_for(std::string_view path);

}  // namespace swiftlet::ground

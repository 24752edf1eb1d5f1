#include "swiftlet/mavlink/param_names.h"

namespace swiftlet::mavlink {

namespace {

bool is_vowel(char c) { return c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u'; }
bool is_separator(char c) { return c == '_' || c == '.'; }

}  // namespace

std::string to_mavlink_name(const std::string& name) {
  std::string s = name;
  const std::size_t group_end = s.find('.') == std::string::npos ? 0 : s.find('.') + 1;
  // Words from the last back to the first after the group; each loses its inner vowels.
  std::size_t end = s.size();
  while (s.size() > kParamIdLength && end > group_end) {
    std::size_t begin = end;
    while (begin > group_end && !is_separator(s[begin - 1])) --begin;
    // Keep the word's first letter; drop vowels after it, from the word's end, only as needed.
    for (std::size_t i = end; i-- > begin + 1 && s.size() > kParamIdLength;) {
      if (is_vowel(s[i])) s.erase(i, 1);
    }
    end = begin > group_end ? begin - 1 : group_end;  // before the separator
  }
  return s.size() <= kParamIdLength ? s : std::string();
}

}  // namespace swiftlet::mavlink

// TextWriter: appends words and numbers to a fixed char buffer, cut at its capacity and always
// NUL-terminated. The core has no heap and no libc formatting (it builds freestanding for the
// Cortex-M4F and the LX106), so status texts and log lines are put together with this.
#pragma once

#include <cstddef>
#include <cstdint>

namespace swiftlet {

class TextWriter {
 public:
  template <std::size_t N>
  explicit TextWriter(char (&buffer)[N]) : TextWriter(buffer, N) {}
  TextWriter(char* buffer, std::size_t capacity);  // capacity counts the NUL; at least 1

  TextWriter& put(const char* s);
  TextWriter& put_uint(std::uint32_t v);
  // A non-negative value with `decimals` (0..3) digits after the point, rounded: 12.3
  TextWriter& put_fixed(float v, int decimals);

  std::size_t size() const { return n_; }

 private:
  char* buf_;
  std::size_t capacity_;
  std::size_t n_ = 0;
};

}  // namespace swiftlet

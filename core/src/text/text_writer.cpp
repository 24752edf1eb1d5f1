#include "swiftlet/text/text_writer.h"

namespace swiftlet {

TextWriter::TextWriter(char* buffer, std::size_t capacity) : buf_(buffer), capacity_(capacity) {
  buf_[0] = '\0';
}

TextWriter& TextWriter::put(const char* s) {
  for (; *s != '\0' && n_ + 1 < capacity_; ++s) buf_[n_++] = *s;
  buf_[n_] = '\0';
  return *this;
}

TextWriter& TextWriter::put_uint(std::uint32_t v) {
  char digits[11];
  int d = 0;
  do {
    digits[d++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  char out[12];
  int o = 0;
  while (d > 0) out[o++] = digits[--d];
  out[o] = '\0';
  return put(out);
}

TextWriter& TextWriter::put_fixed(float v, int decimals) {
  if (!(v >= 0.0f)) v = 0.0f;  // negative or NaN: the texts it serves never hold one
  if (decimals < 0) decimals = 0;
  if (decimals > 3) decimals = 3;
  std::uint32_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  const float scaled = v * static_cast<float>(scale) + 0.5f;
  const std::uint32_t units = scaled < 4.0e9f ? static_cast<std::uint32_t>(scaled) : 4'000'000'000u;
  put_uint(units / scale);
  if (decimals == 0) return *this;
  put(".");
  std::uint32_t frac = units % scale;
  for (std::uint32_t div = scale / 10; div > 0; div /= 10) {
    const char digit[2] = {static_cast<char>('0' + frac / div), '\0'};
    put(digit);
    frac %= div;
  }
  return *this;
}

}  // namespace swiftlet

#include "swiftlet/video/erasure_code.h"

#include <array>
#include <cstring>

namespace swiftlet::video {

namespace {

// Log and antilog tables of GF(2^8) with the polynomial x^8 + x^4 + x^3 + x^2 + 1 (0x11D) and
// generator 2, built at compile time.
struct GfTables {
  std::array<std::uint8_t, 512> exp{};
  std::array<std::uint8_t, 256> log{};
};
constexpr GfTables make_tables() {
  GfTables t;
  unsigned x = 1;
  for (unsigned i = 0; i < 255; ++i) {
    t.exp[i] = static_cast<std::uint8_t>(x);
    t.log[x] = static_cast<std::uint8_t>(i);
    x <<= 1;
    if (x & 0x100) x ^= 0x11D;
  }
  for (unsigned i = 255; i < 512; ++i) t.exp[i] = t.exp[i - 255];
  return t;
}
constexpr GfTables kGf = make_tables();

// dst ^= c * src, through a 256-entry product table for c (one table per row operation).
void multiply_add(std::uint8_t* dst, const std::uint8_t* src, std::uint8_t c, std::size_t size) {
  if (c == 0) return;
  std::uint8_t table[256];
  for (unsigned v = 0; v < 256; ++v) table[v] = gf256_mul(c, static_cast<std::uint8_t>(v));
  for (std::size_t b = 0; b < size; ++b) dst[b] ^= table[src[b]];
}
void multiply(std::uint8_t* dst, std::uint8_t c, std::size_t size) {
  std::uint8_t table[256];
  for (unsigned v = 0; v < 256; ++v) table[v] = gf256_mul(c, static_cast<std::uint8_t>(v));
  for (std::size_t b = 0; b < size; ++b) dst[b] = table[dst[b]];
}

bool valid_shape(std::size_t k, std::size_t m) {
  return k >= 1 && m <= kMaxParitySymbols && k + m <= kMaxFecSymbols;
}

}  // namespace

std::uint8_t gf256_mul(std::uint8_t a, std::uint8_t b) {
  if (a == 0 || b == 0) return 0;
  return kGf.exp[kGf.log[a] + kGf.log[b]];
}

std::uint8_t gf256_inv(std::uint8_t a) { return kGf.exp[255 - kGf.log[a]]; }

std::uint8_t cauchy_coefficient(std::size_t k, std::size_t parity_row, std::size_t data_column) {
  const auto x = static_cast<std::uint8_t>(k + parity_row);
  const auto y = static_cast<std::uint8_t>(data_column);
  return gf256_inv(static_cast<std::uint8_t>(x ^ y));
}

bool erasure_accumulate(const std::uint8_t* symbol, std::size_t i, std::size_t k,
                        std::uint8_t* const* parity, std::size_t m, std::size_t size) {
  if (!valid_shape(k, m) || i >= k) return false;
  for (std::size_t j = 0; j < m; ++j)
    multiply_add(parity[j], symbol, cauchy_coefficient(k, j, i), size);
  return true;
}

bool erasure_encode(const std::uint8_t* const* data, std::size_t k, std::uint8_t* const* parity,
                    std::size_t m, std::size_t size) {
  if (!valid_shape(k, m)) return false;
  for (std::size_t j = 0; j < m; ++j) std::memset(parity[j], 0, size);
  for (std::size_t i = 0; i < k; ++i) erasure_accumulate(data[i], i, k, parity, m, size);
  return true;
}

bool erasure_recover(std::uint8_t* const* data, const bool* data_present, std::size_t k,
                     const std::uint8_t* const* parity, std::size_t m, std::size_t size) {
  if (!valid_shape(k, m)) return false;
  std::size_t missing[kMaxParitySymbols];
  std::size_t rows[kMaxParitySymbols];
  std::size_t e = 0, r = 0;
  for (std::size_t i = 0; i < k; ++i) {
    if (data_present[i]) continue;
    if (e == kMaxParitySymbols) return false;
    missing[e++] = i;
  }
  if (e == 0) return true;
  for (std::size_t j = 0; j < m && r < e; ++j) {
    if (parity[j]) rows[r++] = j;
  }
  if (r < e) return false;

  // Right-hand sides, one per used parity row, written into the missing symbols' buffers:
  // s_r = parity_r - sum over present i of C[r][i] d_i = sum over missing c of C[r][c] d_c.
  std::uint8_t a[kMaxParitySymbols][kMaxParitySymbols];
  for (std::size_t row = 0; row < e; ++row) {
    std::uint8_t* s = data[missing[row]];
    std::memcpy(s, parity[rows[row]], size);
    for (std::size_t i = 0; i < k; ++i) {
      if (data_present[i]) multiply_add(s, data[i], cauchy_coefficient(k, rows[row], i), size);
    }
    for (std::size_t c = 0; c < e; ++c) a[row][c] = cauchy_coefficient(k, rows[row], missing[c]);
  }
  // Gauss-Jordan on [A | s]; every leading minor of a Cauchy matrix is non-zero, so the pivot
  // a[c][c] never vanishes and row c ends holding d_missing[c] in its own buffer.
  for (std::size_t c = 0; c < e; ++c) {
    const std::uint8_t inv = gf256_inv(a[c][c]);
    for (std::size_t j = 0; j < e; ++j) a[c][j] = gf256_mul(a[c][j], inv);
    multiply(data[missing[c]], inv, size);
    for (std::size_t row = 0; row < e; ++row) {
      if (row == c || a[row][c] == 0) continue;
      const std::uint8_t f = a[row][c];
      for (std::size_t j = 0; j < e; ++j) a[row][j] ^= gf256_mul(f, a[c][j]);
      multiply_add(data[missing[row]], data[missing[c]], f, size);
    }
  }
  return true;
}

}  // namespace swiftlet::video

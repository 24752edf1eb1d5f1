// Systematic Cauchy Reed-Solomon erasure code over GF(2^8): k data symbols (chunks) and m parity
// symbols; any k of the k + m recover the frame. Parity row j, data column i uses
// 1 / (x_j + y_i) with x_j = k + j, y_i = i (distinct, so every square submatrix is a
// non-singular Cauchy matrix and elimination never needs a pivot search).
// Written here rather than taken from a library: it runs in the portable core on the drone (no
// heap), and Debian's erasure-code libraries (ISA-L, zfec's Python) do not.
#pragma once

#include <cstddef>
#include <cstdint>

namespace swiftlet::video {

inline constexpr std::size_t kMaxFecSymbols = 255;  // k + m
inline constexpr std::size_t kMaxParitySymbols = 8;

std::uint8_t gf256_mul(std::uint8_t a, std::uint8_t b);
std::uint8_t gf256_inv(std::uint8_t a);  // a != 0
std::uint8_t cauchy_coefficient(std::size_t k, std::size_t parity_row, std::size_t data_column);

// Adds data symbol i's share to every parity symbol (parity zeroed before the first): lets a
// sender build parity chunk by chunk without holding all data symbols in one buffer.
bool erasure_accumulate(const std::uint8_t* symbol, std::size_t i, std::size_t k,
                        std::uint8_t* const* parity, std::size_t m, std::size_t size);

// parity[j][0, size) = sum_i C[j][i] * data[i][0, size). False if k, m are out of range.
bool erasure_encode(const std::uint8_t* const* data, std::size_t k, std::uint8_t* const* parity,
                    std::size_t m, std::size_t size);

// Rebuilds the missing data symbols in place. data[i] must point at writable buffers for every
// i (the missing ones are overwritten); parity[j] may be null when parity symbol j is missing.
// Returns false (nothing rebuilt) when fewer than k symbols are present.
bool erasure_recover(std::uint8_t* const* data, const bool* data_present, std::size_t k,
                     const std::uint8_t* const* parity, std::size_t m, std::size_t size);

}  // namespace swiftlet::video

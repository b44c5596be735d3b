#include "mmocap/io/fixed_decimal.hpp"

#include <array>
#include <bit>
#include <cstdint>
#include <iterator>

namespace mmocap {

namespace {

// 128-bit products (GCC and Clang; __extension__ keeps -pedantic quiet about the type).
__extension__ using Uint128 = unsigned __int128;

constexpr std::array<std::uint64_t, 10> kPow10 = {1,      10,      100,      1000,      10000,
                                                  100000, 1000000, 10000000, 100000000, 1000000000};

// "00" to "99": two digits per division.
constexpr std::array<char, 200> kDigitPairs = [] {
  std::array<char, 200> pairs{};
  for (std::size_t i = 0; i < 100; ++i) {
    pairs[2 * i] = static_cast<char>('0' + i / 10);
    pairs[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return pairs;
}();

// Writes the last `count` digits of `value` ending before `end`, two at a time; returns the first written.
[[gnu::always_inline]] inline char* write_digits_before(char* end, std::uint32_t value, int count) {
  for (; count >= 2; count -= 2) {
    const std::size_t pair = 2 * (value % 100);
    value /= 100;
    *--end = kDigitPairs[pair + 1];
    *--end = kDigitPairs[pair];
  }
  if (count == 1) *--end = static_cast<char>('0' + value % 10);
  return end;
}

// With the precision a constant, its divisions become multiplications.
template <int decimals>
void append_fixed_to(fmt::memory_buffer& out, double value) {
  const auto bits = std::bit_cast<std::uint64_t>(value);
  const bool negative = (bits >> 63) != 0;
  const auto biased = static_cast<int>((bits >> 52) & 0x7ff);
  const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
  // |value| < 2^29 (about 5.4e8): the scaled value below 2^(29+30) fits in 64 bits. Above, and inf and NaN: fmt.
  if (biased >= 1023 + 29) {
    fmt::format_to(std::back_inserter(out), "{:.{}f}", value, decimals);
    return;
  }
  // value = mantissa * 2^-shift exactly (shift >= 53 - 29 = 24 here).
  const std::uint64_t mantissa = biased == 0 ? fraction : fraction | (std::uint64_t{1} << 52);
  const int shift = biased == 0 ? 1074 : 1075 - biased;
  const Uint128 scaled = static_cast<Uint128>(mantissa) * kPow10[static_cast<std::size_t>(decimals)];
  std::uint64_t digits = 0;  // round(value * 10^decimals), exact ties to even
  if (shift < 128) {
    const auto q = static_cast<std::uint64_t>(scaled >> shift);
    const Uint128 rest = scaled & ((static_cast<Uint128>(1) << shift) - 1);
    const Uint128 half = static_cast<Uint128>(1) << (shift - 1);
    digits = q + ((rest > half || (rest == half && (q & 1) != 0)) ? 1 : 0);
  }  // else value * 10^9 < 2^(53+30-128): rounds to 0
  // The integer part (below 2^29: at most 9 digits), the point and exactly `decimals` digits, written from the
  // last into the buffer's own space.
  const std::uint64_t scale = kPow10[static_cast<std::size_t>(decimals)];
  auto whole = static_cast<std::uint32_t>(digits / scale);
  auto fraction_digits = static_cast<std::uint32_t>(digits % scale);
  int whole_length = 1;
  while (whole_length < 10 && whole >= kPow10[static_cast<std::size_t>(whole_length)]) ++whole_length;
  const std::size_t length = (negative ? 1u : 0u) + static_cast<std::size_t>(whole_length) +
                             (decimals > 0 ? 1u + static_cast<std::size_t>(decimals) : 0u);
  const std::size_t start = out.size();
  out.resize(start + length);
  char* p = write_digits_before(out.data() + start + length, fraction_digits, decimals);
  if (decimals > 0) *--p = '.';
  p = write_digits_before(p, whole, whole_length);
  if (negative) *--p = '-';
}

}  // namespace

void append_fixed(fmt::memory_buffer& out, double value, int decimals) {
  switch (decimals) {
    case 0: return append_fixed_to<0>(out, value);
    case 1: return append_fixed_to<1>(out, value);
    case 2: return append_fixed_to<2>(out, value);
    case 3: return append_fixed_to<3>(out, value);
    case 4: return append_fixed_to<4>(out, value);
    case 5: return append_fixed_to<5>(out, value);
    case 6: return append_fixed_to<6>(out, value);
    case 7: return append_fixed_to<7>(out, value);
    case 8: return append_fixed_to<8>(out, value);
    case 9: return append_fixed_to<9>(out, value);
    default: fmt::format_to(std::back_inserter(out), "{:.{}f}", value, decimals);
  }
}

}  // namespace mmocap

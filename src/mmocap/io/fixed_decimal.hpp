#pragma once
// Fixed-point text of a double with a given number of decimals, the same bytes as fmt's "{:.Nf}" (and printf's
// "%.Nf"): the exact binary value rounded to N decimals, exact ties to even, "-" on every negative value including
// -0.0 and those that round to zero. The writers' per-number cost (docs/PERFORMANCE.md): fmt's fixed-precision
// path is exact but general (a bignum fallback); here a value below 2^29 (~5.4e8) in magnitude is its 53-bit
// mantissa times 10^N, shifted right with exact rounding in 128-bit integers. Larger values, inf and NaN go to fmt.

#include <fmt/format.h>

namespace mmocap {

// Appends `value` with `decimals` digits after the point to `out`, as fmt::format("{:.{}f}", value,
// decimals) would (its fast path for 0 to 9 decimals, fmt itself beyond). Never allocates beyond the buffer's growth.
void append_fixed(fmt::memory_buffer& out, double value, int decimals);

}  // namespace mmocap

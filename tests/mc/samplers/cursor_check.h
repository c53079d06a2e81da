// The check shared by the Halton and Sobol cursor tests: from each start index, Cursor::points
// on consecutive spans of `counts` points gives point(i) bit for bit and leaves the cursor at
// the next index; a span that is not whole points is refused.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <vector>

namespace ruleta::mc::test {

template <class Sampler>
void expect_cursor_points_match_point(const Sampler& sampler, std::size_t dim,
                                      std::initializer_list<std::uint64_t> starts,
                                      std::initializer_list<std::size_t> counts) {
  std::vector<double> want(dim);
  for (std::uint64_t start : starts) {
    auto cursor = sampler.cursor(start);
    std::uint64_t i = start;
    for (std::size_t count : counts) {
      std::vector<double> got(count * dim);
      cursor.points(got);
      for (std::size_t p = 0; p < count; ++p, ++i) {
        sampler.point(i, want);
        for (std::size_t d = 0; d < dim; ++d)
          ASSERT_EQ(got[p * dim + d], want[d]) << "index " << i << " dim " << d << " of " << dim;
      }
      ASSERT_EQ(cursor.index(), i);
    }
    std::vector<double> wrong(dim + 1);
    if (dim > 1) {
      EXPECT_THROW(cursor.points(wrong), std::invalid_argument);
    }
  }
}

}  // namespace ruleta::mc::test

// The human output of `integrate` and `solve`: one block of labelled rows,
//
//   method      crude
//   estimate    0.33341(30) (standard error 0.00030)
//   95% CI      [0.33282, 0.33400]
//   samples     1000000 (1000000 evaluations)
//   time        0.0123 s, 81.3 M evaluations/s
//
// values to the precision of their error (cli/value_with_error.h); `solve` repeats the
// estimate and interval rows per point.
#pragma once

#include <cstdint>
#include <string>

namespace ruleta::cli {

// "label       text\n": the label in a column of 12.
std::string text_row(const std::string& label, const std::string& text);

// The z of a two-sided 95 % interval: Student's t with replicates − 1 degrees of freedom when
// the error is the spread of replicates ≥ 2, else the normal 1.959964.
double confidence_z(std::uint64_t replicates);

// The estimate row and, for z > 0, the 95 % CI row [value ∓ z·error]:
//   estimate    <prefix>0.99964(13) (<error_name> 0.00013)
//   95% CI      [0.99938, 0.99990]<ci_note>
// An exact value (error 0) reads "1 (exact)" and its interval [1, 1].
std::string estimate_rows(const std::string& prefix, double value, double error, double z,
                          const std::string& error_name = "standard error",
                          const std::string& ci_note = "");

}  // namespace ruleta::cli

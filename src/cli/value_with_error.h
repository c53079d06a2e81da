// A value written to the precision of its standard error, as physicists write it:
// 0.99964(13) means 0.99964 ± 0.00013 — the digits in parentheses are the error in units of
// the value's last digit.
//
// The rule (text output only; JSON keeps 17 significant digits):
// - The error is rounded to two significant digits, always (the Particle Data Group keeps one
//   digit when the error's leading digits are 355–949; two digits keep every error's rounding
//   within 5 % and give the 95 % interval a meaningful last digit). The value is rounded to the
//   same decimal place, half away from zero.
// - Fixed notation while the larger of |value| and error has its leading digit at 10⁻⁴ … 10⁵
//   and the error's last kept digit is at 10⁰ or below: 0.99964(13), 1234(12), 0.00(50).
// - Scientific notation otherwise, the exponent that of the larger of |value| and error:
//   1.2346(12)e+05, 1.2340(56)e-07, 1.235(12)e+04 (for 12345 ± 123: no ambiguous zeros).
// - Error 0: the value in the fewest digits that read back exactly, "1 (exact)".
// - A value that is NaN or infinite: "nan", "inf", "-inf"; a finite value whose error is NaN or
//   infinite: the value to 10 significant digits, "0.3333333333 ± inf".
// - An error below the value's double precision (more than 17 significant digits would be
//   needed): "v ± e" with 17 and 2 significant digits.
#pragma once

#include <string>

namespace ruleta::cli {

// Where the digits of a value with its error stop: the last kept digit is at 10^place, and the
// text is scientific with the given exponent, or fixed.
struct ErrorPrecision {
  int place = 0;
  bool scientific = false;
  int exponent = 0;  // scientific only
};

// The precision of `value` ± `error` by the rule above (error finite and > 0).
ErrorPrecision precision_of(double value, double error);

// `x` with its digits down to p.place ("0.99938", "1.2322e+05"); in scientific notation with
// x's own exponent, so both ends of an interval read naturally.
std::string format_to_precision(double x, const ErrorPrecision& p);

// "0.99964(13)", "1.2346(12)e+05", "1 (exact)", "nan", "0.3333333333 ± inf".
std::string format_value_with_error(double value, double error);

// Whether format_value_with_error writes the error in parentheses (value and error finite,
// error > 0 and within the value's double precision) — rather than "(exact)", "nan" or "±".
bool error_in_parentheses(double value, double error);

// The error alone at the same precision: "0.00013", "1.2e+02"; "0" and "nan"/"inf" as is.
std::string format_error(double value, double error);

// "[lower, upper]" to the precision of value ± error.
std::string format_interval(double lower, double upper, double value, double error);

// The fewest digits that read back as exactly `x` ("0.1", "1", "1e+300"); "nan", "inf".
std::string format_shortest(double x);

}  // namespace ruleta::cli

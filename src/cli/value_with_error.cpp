#include "cli/value_with_error.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ruleta::cli {

namespace {

// Significant digits a double can carry: past them the error's digits would be rounding noise.
constexpr int max_significant_digits = 17;

// |x| / 10^place, in long double: 10^place is exact there up to 10^27, and its range covers
// every double's place (10^±330).
long double in_units_of(double x, int place) {
  return std::fabs(static_cast<long double>(x)) / std::pow(10.0L, place);
}

long long rounded_units(double x, int place) { return std::llround(in_units_of(x, place)); }

int leading_exponent(double x) { return static_cast<int>(std::floor(std::log10(std::fabs(x)))); }

int digit_count(long long m) { return static_cast<int>(std::to_string(m).size()); }

// m · 10^(place − shift) written with max(0, shift − place) decimals: the mantissa of a
// scientific number of exponent `shift`, or a fixed number for shift 0.
std::string decimal(long long m, bool negative, int place, int shift) {
  const int decimals = shift - place;
  std::string digits = std::to_string(m);
  if (decimals > 0) {
    if (static_cast<int>(digits.size()) <= decimals)
      digits.insert(0, decimals + 1 - digits.size(), '0');
    digits.insert(digits.size() - decimals, ".");
  } else {
    digits.append(-decimals, '0');
  }
  return (negative && m != 0 ? "-" : "") + digits;
}

std::string exponent_suffix(int exponent) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "e%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
  return buf;
}

std::string printf_g(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

// The error's last kept digit: two significant digits, after rounding (0.0999 → 0.10).
int error_place(double error) {
  int place = leading_exponent(error) - 1;
  while (rounded_units(error, place) >= 100) ++place;
  while (rounded_units(error, place) < 10) --place;  // log10 a hair low or high
  return place;
}

bool beyond_double(double value, double error) {
  return value != 0.0 && leading_exponent(value) - error_place(error) + 1 > max_significant_digits;
}

}  // namespace

ErrorPrecision precision_of(double value, double error) {
  ErrorPrecision p;
  p.place = error_place(error);
  const long long m = rounded_units(value, p.place);
  const int value_leading = m == 0 ? p.place : p.place + digit_count(m) - 1;
  const int leading = std::max(value_leading, p.place + 1);  // the rounded error has two digits
  p.scientific = leading > 5 || leading < -4 || p.place > 0;
  p.exponent = p.scientific ? leading : 0;
  return p;
}

std::string format_to_precision(double x, const ErrorPrecision& p) {
  if (!std::isfinite(x)) return format_shortest(x);
  const long long m = rounded_units(x, p.place);
  if (!p.scientific) return decimal(m, x < 0, p.place, 0);
  const int exponent = m == 0 ? p.exponent : p.place + digit_count(m) - 1;
  return decimal(m, x < 0, p.place, exponent) + exponent_suffix(exponent);
}

std::string format_value_with_error(double value, double error) {
  if (!std::isfinite(value)) return format_shortest(value);
  if (!(error >= 0.0) || std::isinf(error))
    return printf_g(value, 10) + " ± " + (std::isinf(error) ? "inf" : "nan");
  if (error == 0.0) return format_shortest(value) + " (exact)";
  if (beyond_double(value, error)) return printf_g(value, 17) + " ± " + printf_g(error, 2);
  const ErrorPrecision p = precision_of(value, error);
  const std::string digits = decimal(rounded_units(value, p.place), value < 0, p.place, p.exponent);
  const std::string in_parentheses = "(" + std::to_string(rounded_units(error, p.place)) + ")";
  return digits + in_parentheses + (p.scientific ? exponent_suffix(p.exponent) : "");
}

bool error_in_parentheses(double value, double error) {
  return std::isfinite(value) && std::isfinite(error) && error > 0.0 &&
         !beyond_double(value, error);
}

std::string format_error(double value, double error) {
  if (!std::isfinite(value) || !std::isfinite(error) || error <= 0.0) return format_shortest(error);
  if (beyond_double(value, error)) return printf_g(error, 2);
  return format_to_precision(error, precision_of(value, error));
}

std::string format_interval(double lower, double upper, double value, double error) {
  const auto text = [&](double x) {
    if (!std::isfinite(value) || !std::isfinite(error) || error < 0.0) return printf_g(x, 10);
    if (error == 0.0) return format_shortest(x);
    if (beyond_double(value, error)) return printf_g(x, 17);
    return format_to_precision(x, precision_of(value, error));
  };
  return "[" + text(lower) + ", " + text(upper) + "]";
}

std::string format_shortest(double x) {
  if (std::isnan(x)) return "nan";
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc{} ? std::string(buf, end) : printf_g(x, 17);
}

}  // namespace ruleta::cli

// The one number formatter of the outputs (number_format.hpp).
#include "io/number_format.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace impactdem {

std::string format_number(double v, const char* format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string format_finite(double v, const char* format) { return std::isfinite(v) ? format_number(v, format) : "—"; }

std::string short_number(double v) {
  std::string s = format_number(v, "%g");
  const auto e = s.find('e');
  if (e == std::string::npos) return s;
  std::size_t digits = e + 1;
  if (digits < s.size() && (s[digits] == '-' || s[digits] == '+')) ++digits;
  std::size_t first = digits;
  while (first + 1 < s.size() && s[first] == '0') ++first;
  s.erase(digits, first - digits);
  if (s[e + 1] == '+') s.erase(e + 1, 1);
  return s;
}

std::string csv_row(const std::vector<double>& values, const char* format) {
  std::string s;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k) s += ',';
    s += format_number(values[k], format);
  }
  return s + "\n";
}

double as_written(double v, const char* format) { return std::strtod(format_number(v, format).c_str(), nullptr); }

}  // namespace impactdem

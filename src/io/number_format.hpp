#pragma once
// The one number formatter of the outputs: a double as text, printf-style.
#include <string>
#include <vector>

namespace impactdem {

// `v` in the printf conversion `format` (one double conversion, e.g. "%.17g",
// which round-trips a double exactly; "%.10g" for series columns).
std::string format_number(double v, const char* format = "%.17g");

// `v` in `format` when it is finite, "—" for NaN or ±∞: the cells of the
// report tables, where a missing value reads as a dash.
std::string format_finite(double v, const char* format);

// The shortest plain form for text meant to be read: "%g" with the exponent's
// leading zeros dropped (5 → "5", 1e-6 → "1e-6", 0.02 → "0.02").
std::string short_number(double v);

// One CSV line: the values in `format`, comma-separated, with a newline.
std::string csv_row(const std::vector<double>& values, const char* format = "%.10g");

// `v` as it reads back from its text in `format` (what a CSV reader sees).
double as_written(double v, const char* format);

}  // namespace impactdem

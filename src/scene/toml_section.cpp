#include "scene/toml_section.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace impactdem {

// The text with every non-ASCII byte replaced by '=' is parsed first: inside
// a string or a comment that changes nothing of the structure, while anywhere
// else a run of '=' (a UTF-8 character is two bytes or more) is a syntax
// error. So toml++'s own lexer decides where the characters are, and the
// original text reaches toml++ only when they all sit in strings and comments.
void check_toml_text(std::string_view text, const std::string& file) {
  if (std::none_of(text.begin(), text.end(), [](char c) { return static_cast<unsigned char>(c) >= 0x80; })) return;
  std::string ascii(text);
  for (char& c : ascii)
    if (static_cast<unsigned char>(c) >= 0x80) c = '=';
  try {
    (void)toml::parse(ascii, file);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << file << ':' << e.source().begin.line << ':' << e.source().begin.column << ": malformed TOML: "
      << e.description() << " (a non-ASCII character outside a string or comment reads as '=' here)";
    throw SceneError(s.str());
  }
}

TomlSection::TomlSection(const toml::table& table, std::string name, std::string file)
    : table_(table), name_(std::move(name)), file_(std::move(file)) {}

std::string TomlSection::location(const toml::source_region& where) const {
  std::ostringstream s;
  s << file_;
  if (where.begin.line > 0) s << ':' << where.begin.line << ':' << where.begin.column;
  else s << " (value from --set)";
  return s.str();
}

void TomlSection::fail_at(const toml::source_region& where, std::string_view key,
                          const std::string& what) const {
  throw SceneError(location(where) + ": " + name_ + " " + std::string(key) + ": " + what);
}

void TomlSection::fail(std::string_view key, const std::string& what) const {
  const toml::node* n = table_.get(key);
  fail_at(n ? n->source() : table_.source(), key, what);
}

const toml::node* TomlSection::find(std::string_view key) {
  used_.emplace(key);
  return table_.get(key);
}

// Every number of a scene is a physical quantity: inf and nan (valid TOML
// floats) are refused here, before any range check (`!(x > 0)` would let
// inf through, docs/scenes.md).
double TomlSection::finite_number(const toml::node& e, const toml::node& where, std::string_view key,
                                  const char* expected) const {
  double v = 0.0;
  if (auto d = e.value_exact<double>()) v = *d;
  else if (auto i = e.value_exact<std::int64_t>()) v = static_cast<double>(*i);
  else fail_at(where.source(), key, expected);
  if (!std::isfinite(v)) {
    std::ostringstream s;
    s << "must be a finite number (got " << v << ")";
    fail_at(where.source(), key, s.str());
  }
  return v;
}

bool TomlSection::read(std::string_view key, double& out) {
  const toml::node* n = find(key);
  if (!n) return false;
  out = finite_number(*n, *n, key, "expected a number");
  return true;
}

bool TomlSection::read(std::string_view key, std::int64_t& out) {
  const toml::node* n = find(key);
  if (!n) return false;
  if (auto i = n->value_exact<std::int64_t>()) out = *i;
  else fail_at(n->source(), key, "expected an integer");
  return true;
}

bool TomlSection::read(std::string_view key, std::uint64_t& out) {
  std::int64_t v = 0;
  if (!read(key, v)) return false;
  if (v < 0) fail(key, "must be ≥ 0 (got " + std::to_string(v) + ")");
  out = static_cast<std::uint64_t>(v);
  return true;
}

bool TomlSection::read(std::string_view key, bool& out) {
  const toml::node* n = find(key);
  if (!n) return false;
  if (auto b = n->value_exact<bool>()) out = *b;
  else fail_at(n->source(), key, "expected true or false");
  return true;
}

bool TomlSection::read(std::string_view key, std::string& out) {
  const toml::node* n = find(key);
  if (!n) return false;
  if (auto s = n->value_exact<std::string>()) out = *s;
  else fail_at(n->source(), key, "expected a string");
  return true;
}

bool TomlSection::read(std::string_view key, Vec3& out) {
  const toml::node* n = find(key);
  if (!n) return false;
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3) fail_at(n->source(), key, "expected an array of 3 numbers");
  for (std::size_t c = 0; c < 3; ++c) out[c] = finite_number(*a->get(c), *n, key, "expected an array of 3 numbers");
  return true;
}

bool TomlSection::read_pair(std::string_view key, double& a, double& b) {
  const toml::node* n = find(key);
  if (!n) return false;
  const toml::array* arr = n->as_array();
  if (!arr || arr->size() != 2) fail_at(n->source(), key, "expected an array of 2 numbers");
  a = finite_number(*arr->get(0), *n, key, "expected an array of 2 numbers");
  b = finite_number(*arr->get(1), *n, key, "expected an array of 2 numbers");
  return true;
}

namespace {
std::string shown(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

void TomlSection::check_positive(std::string_view key, double value) {
  if (!(value > 0.0)) fail(key, "must be > 0 (got " + shown(value) + ")");
}

void TomlSection::check_non_negative(std::string_view key, double value) {
  if (!(value >= 0.0)) fail(key, "must be ≥ 0 (got " + shown(value) + ")");
}

void TomlSection::check_range_half_open(std::string_view key, double value, double lo, double hi) {
  if (!(value >= lo && value < hi))
    fail(key, "must be in [" + shown(lo) + ", " + shown(hi) + ") (got " + shown(value) + ")");
}

void TomlSection::finish() const {
  for (auto&& [key, node] : table_) {
    if (!used_.contains(key.str()))
      fail_at(key.source().begin.line ? key.source() : node.source(), key.str(), "unknown key");
  }
}

}  // namespace impactdem

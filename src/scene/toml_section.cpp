#include "scene/toml_section.hpp"

#include <sstream>

namespace impactdem {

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

bool TomlSection::read(std::string_view key, double& out) {
  const toml::node* n = find(key);
  if (!n) return false;
  if (auto v = n->value_exact<double>()) out = *v;
  else if (auto i = n->value_exact<std::int64_t>()) out = static_cast<double>(*i);
  else fail_at(n->source(), key, "expected a number");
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
  for (std::size_t c = 0; c < 3; ++c) {
    const toml::node& e = *a->get(c);
    if (auto v = e.value_exact<double>()) out[c] = *v;
    else if (auto i = e.value_exact<std::int64_t>()) out[c] = static_cast<double>(*i);
    else fail_at(n->source(), key, "expected an array of 3 numbers");
  }
  return true;
}

bool TomlSection::read_pair(std::string_view key, double& a, double& b) {
  const toml::node* n = find(key);
  if (!n) return false;
  const toml::array* arr = n->as_array();
  auto number = [&](std::size_t c) {
    const toml::node& e = *arr->get(c);
    if (auto v = e.value_exact<double>()) return *v;
    if (auto i = e.value_exact<std::int64_t>()) return static_cast<double>(*i);
    fail_at(n->source(), key, "expected an array of 2 numbers");
  };
  if (!arr || arr->size() != 2) fail_at(n->source(), key, "expected an array of 2 numbers");
  a = number(0);
  b = number(1);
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

#pragma once
// Strict reading of one TOML table into plain structs: every key read is
// recorded, finish() rejects the rest; every error names file, line, key.
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <toml++/toml.h>

#include "physics/vec3.hpp"
#include "scene/scene_error.hpp"

namespace impactdem {

// Refuses, with a SceneError at FILE:LINE:COL, a non-ASCII character outside
// a string or a comment — which TOML forbids anyway — before the text reaches
// toml++: its parser (3.3) hits __builtin_unreachable on some of them
// (undefined behaviour, found by tests/fuzz/fuzz_scene). Call it on every
// document given to toml::parse.
void check_toml_text(std::string_view text, const std::string& file);

class TomlSection {
 public:
  // `name` is how the section is shown in messages: "[contact]", "[[particle]] #2".
  TomlSection(const toml::table& table, std::string name, std::string file);

  // Optional keys: leave `out` at its default when absent.
  bool read(std::string_view key, double& out);
  bool read(std::string_view key, std::int64_t& out);
  bool read(std::string_view key, std::uint64_t& out);
  bool read(std::string_view key, bool& out);
  bool read(std::string_view key, std::string& out);
  bool read(std::string_view key, Vec3& out);
  bool read_pair(std::string_view key, double& a, double& b);

  // Required keys: error when absent.
  template <class T>
  void require(std::string_view key, T& out) {
    if (!read(key, out)) fail_at(table_.source(), key, "required value is missing");
  }

  // Range checks, called after read(); they cite the key's own line.
  void check_positive(std::string_view key, double value);
  void check_non_negative(std::string_view key, double value);
  void check_range_half_open(std::string_view key, double value, double lo, double hi);

  // Rejects any key that no read() asked for.
  void finish() const;

  [[noreturn]] void fail(std::string_view key, const std::string& what) const;

 private:
  const toml::node* find(std::string_view key);
  // The number in `e` (an integer or a float), refusing inf and nan; errors cite `where`.
  double finite_number(const toml::node& e, const toml::node& where, std::string_view key,
                       const char* expected) const;
  [[noreturn]] void fail_at(const toml::source_region& where, std::string_view key,
                            const std::string& what) const;
  std::string location(const toml::source_region& where) const;

  const toml::table& table_;
  std::string name_;
  std::string file_;
  std::set<std::string, std::less<>> used_;
};

}  // namespace impactdem

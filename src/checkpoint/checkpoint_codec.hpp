#pragma once
// The byte codec of checkpoints (docs/bed.md "Checkpoints and resume"): one
// visitor per section writes (Writer) or reads (Reader) the fields in file
// order, so every field list exists once. The bed payload's visitor lives
// in checkpoint/checkpoint.cpp; the impact phase's section in
// runs/impact_checkpoint.cpp.
//
// The kinds of field:
//   field(pod)    the value's bytes
//   field(Vec3)   three doubles
//   field(vector) u64 length, then the elements' bytes
//   field(string) u64 length, then the bytes
//   list(v, each) u64 count, then each element through `each`
//   flag(bool)    one byte, 0 or 1
//   optional(o, each)  flag(present), then the value through `each`
// Native byte order (the header's byte-order tag refuses the other one).
#include <cstdint>
#include <cstring>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "provenance/fnv1a.hpp"
#include "physics/vec3.hpp"

namespace impactdem::bed {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Byte sinks of the Writer. A payload is encoded twice — once into a
// HashSink (its size and FNV-1a for the header), once into the file — so a
// checkpoint is never held in memory whole (docs/performance.md, "Memory
// per grain").
struct HashSink {
  std::uint64_t size = 0;
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a 64 offset basis (provenance/fnv1a.hpp)
  void put(const char* p, std::size_t n) {
    hash = fnv1a(p, n, hash);
    size += n;
  }
};
struct StreamSink {
  std::ostream& out;
  void put(const char* p, std::size_t n) { out.write(p, static_cast<std::streamsize>(n)); }
};
struct StringSink {
  std::string& out;
  void put(const char* p, std::size_t n) { out.append(p, n); }
};

template <class Sink>
class Writer {
 public:
  explicit Writer(Sink& sink) : sink_(sink) {}
  template <class T>
  void field(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    sink_.put(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void field(const Vec3& v) {
    for (int k = 0; k < 3; ++k) field<double>(v[k]);
  }
  template <class T>
  void field(const std::vector<T>& v) {
    field<std::uint64_t>(v.size());
    sink_.put(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void field(const std::string& s) {
    field<std::uint64_t>(s.size());
    sink_.put(s.data(), s.size());
  }
  template <class Container, class F>
  void list(const Container& v, F each) {
    field<std::uint64_t>(v.size());
    for (const auto& e : v) each(*this, e);
  }
  void flag(bool b) { field<std::uint8_t>(b); }
  template <class T, class F>
  void optional(const std::optional<T>& v, F each) {
    flag(v.has_value());
    if (v) each(*this, *v);
  }
  void raw(const char* p, std::size_t n) { sink_.put(p, n); }

 private:
  Sink& sink_;
};

// Reads fields from `b` starting at `pos`; every length is checked against
// what is left, so a damaged file ends in a CheckpointError naming `where`.
class Reader {
 public:
  Reader(const std::string& b, std::size_t pos, std::string where) : b_(b), pos_(pos), where_(std::move(where)) {}
  template <class T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <class T>
  void field(T& v) {
    v = pod<T>();
  }
  void field(Vec3& v) {
    for (int k = 0; k < 3; ++k) v[k] = pod<double>();
  }
  template <class T>
  void field(std::vector<T>& v) {
    const auto n = pod<std::uint64_t>();
    if (n > b_.size()) fail("an array length is corrupt");
    need(n * sizeof(T));
    v.resize(n);
    if (n > 0) std::memcpy(static_cast<void*>(v.data()), b_.data() + pos_, n * sizeof(T));  // (data() may be null)
    pos_ += n * sizeof(T);
  }
  void field(std::string& s) {
    const auto n = pod<std::uint64_t>();
    need(n);
    s = b_.substr(pos_, n);
    pos_ += n;
  }
  template <class Container, class F>
  void list(Container& v, F each) {
    const auto n = pod<std::uint64_t>();
    if (n > b_.size() - pos_) fail("a list length is corrupt");  // every element takes ≥ 1 byte
    for (std::uint64_t k = 0; k < n; ++k) {
      typename Container::value_type e{};
      each(*this, e);
      v.push_back(std::move(e));
    }
  }
  void flag(bool& b) { b = pod<std::uint8_t>() != 0; }
  template <class T, class F>
  void optional(std::optional<T>& v, F each) {
    bool present = false;
    flag(present);
    v.reset();
    if (!present) return;
    T e{};
    each(*this, e);
    v = std::move(e);
  }
  std::size_t pos() const { return pos_; }
  bool at_end() const { return pos_ == b_.size(); }
  [[noreturn]] void fail(const std::string& what) const {
    throw CheckpointError(where_ + ": not a usable impactdem checkpoint: " + what);
  }

 private:
  void need(std::size_t n) const {
    if (n > b_.size() - pos_) fail("the file is truncated");  // (pos_ + n could wrap around)
  }
  const std::string& b_;
  std::size_t pos_;
  std::string where_;
};

}  // namespace impactdem::bed

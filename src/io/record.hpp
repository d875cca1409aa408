#pragma once
// One description of a stored record that its writer and its reader both
// walk, so that a field cannot be written and forgotten on read.
//
// A record's schema is a function template over an archive and the record,
//     template <class A, class R> void thing_fields(A&& a, R& r);
// walked with an H5Out and a const record to write it, with an H5In and a
// record to fill to read it back. Both archives have the same members:
//   field(path, v)          a number, bool or string as a scalar attribute,
//   field(path, v, units)   a std::vector of numbers as a dataset (with the
//                           string attribute "units" if non-empty);
//   field(path, v, codec)   stored as codec.encode(v), read back with
//                           codec.decode(stored, v) (e.g. an enum as a word);
//   derived(path, v)        write-only: computed from the record (a ratio, a
//                           units string, a copy for a reader of the file);
//                           the reader skips it. v may be a callable, called
//                           only when writing;
//   constant(path, s, what) a fixed string (a format tag): the reader
//                           refuses a file without it as "not <what>";
//   optional(path, w, fn)   fn() walked if w (writer), if <path> exists
//                           (reader): a group written only when it applies;
//   list(group, v, fn)      <group>@count, then fn(archive at <group>/<k>,
//                           v[k]) for each element;
//   keys(path, m)           the keys of a map as one attribute ("a b c");
//                           the reader creates those entries (walk the keys
//                           before the entries: for (auto& [k, v] : m) ...);
//   each(m, names, fn)      fn(name, entry) for a fixed list of names; the
//                           writer's map must hold exactly those;
//   at(group)               the same archive rooted at <root>/<group>;
//   root()                  that group (and file(), the reader's file name).
// Paths are relative to the archive's root: "params/N" is the attribute N of
// the group <root>/params for a scalar, the dataset <root>/params/N for a
// vector. io::is_reader<A> tells the two apart for the steps a reader takes
// after some fields (check sizes, recompute what is not stored):
//     if constexpr (io::is_reader<A>) { ... }
// Nothing here knows a physical quantity: the schemas live with their records.
#include <concepts>
#include <cstdint>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "base/error.hpp"
#include "io/h5file.hpp"
#include "io/table.hpp"

namespace cdrheo::io {

template <class A>
inline constexpr bool is_reader = std::remove_cvref_t<A>::reading;

namespace record_detail {

template <class T>
inline constexpr bool is_vector = false;
template <class T>
inline constexpr bool is_vector<std::vector<T>> = true;

template <class T, class Codec>
concept CodecFor = requires(const Codec& c, const T& v) { c.encode(v); };

inline std::string join(const std::string& root, const std::string& rel) {
  if (rel.empty()) return root;
  return root == "/" ? "/" + rel : root + "/" + rel;
}

// {group, attribute name} of an attribute path under root.
inline std::pair<std::string, std::string> attr_path(const std::string& root, const std::string& rel) {
  const std::size_t slash = rel.rfind('/');
  if (slash == std::string::npos) return {root, rel};
  return {join(root, rel.substr(0, slash)), rel.substr(slash + 1)};
}

}  // namespace record_detail

// Writes a record's fields into an open H5Writer (see the header comment).
class H5Out {
 public:
  static constexpr bool reading = false;
  explicit H5Out(H5Writer& h5, const std::string& root = "/") : h5_(&h5), root_(root.empty() ? "/" : root) {}
  H5Out at(const std::string& group) const { return H5Out(*h5_, record_detail::join(root_, group)); }
  const std::string& root() const { return root_; }

  void field(const std::string& path, const double& v) {
    const auto [g, n] = record_detail::attr_path(root_, path);
    h5_->attr(g, n, v);
  }
  template <std::integral T>
  void field(const std::string& path, const T& v) {
    const auto [g, n] = record_detail::attr_path(root_, path);
    h5_->attr(g, n, static_cast<std::int64_t>(v));
  }
  void field(const std::string& path, const std::string& v) {
    const auto [g, n] = record_detail::attr_path(root_, path);
    h5_->attr(g, n, v);
  }
  void field(const std::string& path, const std::vector<double>& v, const std::string& units = "") {
    h5_->dataset(record_detail::join(root_, path), v, units);
  }
  template <std::integral T>
  void field(const std::string& path, const std::vector<T>& v, const std::string& units = "") {
    std::vector<std::int64_t> w;
    w.reserve(v.size());
    for (const T& x : v) w.push_back(static_cast<std::int64_t>(x));
    h5_->dataset(record_detail::join(root_, path), w, units);
  }
  template <class T, class Codec>
    requires record_detail::CodecFor<T, Codec>
  void field(const std::string& path, const T& v, const Codec& codec, const std::string& units = "") {
    put(path, codec.encode(v), units);
  }

  template <class T>
  void derived(const std::string& path, const T& v, const std::string& units = "") {
    if constexpr (std::invocable<const T&>)
      put(path, v(), units);
    else
      put(path, v, units);
  }
  void constant(const std::string& path, const std::string& value, const std::string& /*what*/) {
    field(path, value);
  }
  template <class F>
  void optional(const std::string& /*path*/, bool written, F&& fn) {
    if (written) fn();
  }
  template <class T, class F>
  void list(const std::string& group, const std::vector<T>& v, F&& fn) {
    field(group + "/count", static_cast<std::int64_t>(v.size()));
    for (std::size_t k = 0; k < v.size(); ++k) fn(at(group + "/" + std::to_string(k)), v[k]);
  }
  template <class V>
  void keys(const std::string& path, const std::map<std::string, V>& m) {
    std::string s;
    for (const auto& kv : m) {
      if (kv.first.empty() || kv.first.find_first_of(" \t\n") != std::string::npos)
        throw Error("record " + record_detail::join(root_, path) + ": key '" + kv.first +
                    "' is empty or holds a blank");
      s += (s.empty() ? "" : " ") + kv.first;
    }
    field(path, s);
  }
  template <class V, class F>
  void each(const std::map<std::string, V>& m, const std::vector<std::string>& names, F&& fn) {
    std::size_t found = 0;
    for (const auto& name : names) found += m.count(name);
    if (found != m.size() || found != names.size())
      throw Error("record under " + root_ + ": the entries to write (" + joined(m) +
                  ") are not the schema's list of names");
    for (const auto& name : names) fn(name, m.at(name));
  }

 private:
  template <class S>
  void put(const std::string& path, const S& s, const std::string& units) {
    if constexpr (record_detail::is_vector<S>)
      field(path, s, units);
    else if constexpr (std::is_arithmetic_v<S>)
      field(path, s);
    else
      field(path, std::string(s));
  }
  template <class V>
  static std::string joined(const std::map<std::string, V>& m) {
    std::string s;
    for (const auto& kv : m) s += (s.empty() ? "" : " ") + kv.first;
    return s;
  }

  H5Writer* h5_;
  std::string root_;
};

// Reads a record's fields back from an H5Reader: the same walk, bit-exact.
// A missing or mistyped item throws cdrheo::Error naming the file and item.
class H5In {
 public:
  static constexpr bool reading = true;
  explicit H5In(const H5Reader& h5, const std::string& root = "/") : h5_(&h5), root_(root.empty() ? "/" : root) {}
  H5In at(const std::string& group) const { return H5In(*h5_, record_detail::join(root_, group)); }
  const std::string& root() const { return root_; }
  const std::string& file() const { return h5_->path(); }

  void field(const std::string& path, double& v) const {
    const auto [g, n] = record_detail::attr_path(root_, path);
    v = h5_->attr_double(g, n);
  }
  template <std::integral T>
  void field(const std::string& path, T& v) const {
    const auto [g, n] = record_detail::attr_path(root_, path);
    const std::int64_t i = h5_->attr_int(g, n);
    if constexpr (std::same_as<T, bool>)
      v = i != 0;
    else
      v = static_cast<T>(i);
  }
  void field(const std::string& path, std::string& v) const {
    const auto [g, n] = record_detail::attr_path(root_, path);
    v = h5_->attr_string(g, n);
  }
  void field(const std::string& path, std::vector<double>& v, const std::string& /*units*/ = "") const {
    v = h5_->read_doubles(record_detail::join(root_, path));
  }
  template <std::integral T>
  void field(const std::string& path, std::vector<T>& v, const std::string& /*units*/ = "") const {
    v.clear();
    for (std::int64_t x : h5_->read_ints(record_detail::join(root_, path))) v.push_back(static_cast<T>(x));
  }
  template <class T, class Codec>
    requires record_detail::CodecFor<T, Codec>
  void field(const std::string& path, T& v, const Codec& codec, const std::string& /*units*/ = "") const {
    std::remove_cvref_t<decltype(codec.encode(v))> stored;
    field(path, stored);
    try {
      codec.decode(stored, v);
    } catch (const Error& e) {
      throw Error("'" + h5_->path() + "': " + record_detail::join(root_, path) + ": " + e.what());
    }
  }

  template <class T>
  void derived(const std::string& /*path*/, const T& /*v*/, const std::string& /*units*/ = "") const {}
  void constant(const std::string& path, const std::string& value, const std::string& what) const {
    const auto [g, n] = record_detail::attr_path(root_, path);
    if (!h5_->has_attr(g, n) || !h5_->attr_is_string(g, n) || h5_->attr_string(g, n) != value)
      throw Error("'" + h5_->path() + "' is not " + what);
  }
  template <class F>
  void optional(const std::string& path, bool /*written*/, F&& fn) const {
    if (h5_->has(record_detail::join(root_, path))) fn();
  }
  template <class T, class F>
  void list(const std::string& group, std::vector<T>& v, F&& fn) const {
    std::int64_t count = 0;
    field(group + "/count", count);
    if (count < 0) throw Error("'" + h5_->path() + "': " + record_detail::join(root_, group) + " has a negative count");
    v.clear();
    v.resize(static_cast<std::size_t>(count));
    for (std::size_t k = 0; k < v.size(); ++k) fn(at(group + "/" + std::to_string(k)), v[k]);
  }
  template <class V>
  void keys(const std::string& path, std::map<std::string, V>& m) const {
    std::string s;
    field(path, s);
    m.clear();
    for (const auto& k : split_words(s)) m[k];
  }
  template <class V, class F>
  void each(std::map<std::string, V>& m, const std::vector<std::string>& names, F&& fn) const {
    m.clear();
    for (const auto& name : names) fn(name, m[name]);
  }

 private:
  const H5Reader* h5_;
  std::string root_;
};

}  // namespace cdrheo::io

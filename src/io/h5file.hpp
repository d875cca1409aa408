#pragma once
// Thin RAII wrapper over the HDF5 C API: the few operations the drivers need
// to store results (scalar attributes, 1-D/2-D numeric datasets) and the
// tests need to read them back.
//
// Conventions:
//  - Paths are absolute HDF5 paths ("/series/p"); a missing leading '/' is
//    added. Intermediate groups are created automatically.
//  - Strings are stored as fixed-length, NUL-terminated UTF-8 (one string per
//    attribute, no global heap). h5py reads them as bytes: use .decode().
//    The reader also accepts variable-length strings written by other tools.
//  - Output is byte-for-byte deterministic: object time stamps are off and the
//    file format is pinned to the HDF5 1.8 layout (readable by HDF5 >= 1.8).
//  - The HDF5 library is not thread-safe in the Debian serial build: use these
//    classes from one thread at a time.
#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace cdrheo::io {

// Owns one HDF5 identifier and closes it with the matching H5?close function.
class H5Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Handle() = default;
  H5Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  H5Handle(H5Handle&& other) noexcept { swap(other); }
  H5Handle& operator=(H5Handle&& other) noexcept {
    H5Handle tmp(std::move(other));
    swap(tmp);
    return *this;
  }
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  ~H5Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now; returns false if HDF5 reported an error while closing.
  bool reset() {
    bool ok = true;
    if (id_ >= 0 && close_) ok = close_(id_) >= 0;
    id_ = H5I_INVALID_HID;
    return ok;
  }

 private:
  void swap(H5Handle& other) noexcept {
    std::swap(id_, other.id_);
    std::swap(close_, other.close_);
  }
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// Writes a new HDF5 file atomically: everything goes to "<path>.tmp-<pid>",
// and commit() renames it onto <path>. Without commit() the temporary is
// removed, so an aborted run never leaves a partial file under <path>.
class H5Writer {
 public:
  explicit H5Writer(std::string path);
  ~H5Writer();
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  // Closes the file and renames it onto path(). No writes are allowed after.
  void commit();
  const std::string& path() const { return path_; }

  // Scalar attribute on a group (created if missing) or an existing dataset.
  // Writing an existing attribute again replaces it.
  void attr(const std::string& group, const std::string& name, double value);
  void attr(const std::string& group, const std::string& name, std::int64_t value);
  void attr(const std::string& group, const std::string& name, int value) {
    attr(group, name, static_cast<std::int64_t>(value));
  }
  void attr(const std::string& group, const std::string& name, const std::string& value);
  void attr(const std::string& group, const std::string& name, const char* value) {
    attr(group, name, std::string(value));
  }

  // Datasets; a non-empty units is stored as string attribute "units".
  // Zero-length datasets are allowed. Writing an existing dataset throws.
  void dataset(const std::string& path, const std::vector<double>& data,
               const std::string& units = "");
  void dataset(const std::string& path, const std::vector<std::int64_t>& data,
               const std::string& units = "");
  void dataset2d(const std::string& path, const std::vector<double>& row_major,
                 std::size_t rows, std::size_t cols, const std::string& units = "");
  // String attribute on an existing dataset.
  void dataset_attr(const std::string& dataset_path, const std::string& name,
                    const std::string& value);

 private:
  hid_t file() const;
  H5Handle open_or_create_group(const std::string& group);
  void write_dataset(const std::string& path, hid_t mem_type, const void* data,
                     const std::vector<hsize_t>& dims, const std::string& units);
  void write_attr(hid_t obj, const std::string& where, const std::string& name,
                  hid_t mem_type, hid_t file_type, const void* value);
  void write_string_attr(hid_t obj, const std::string& where, const std::string& name,
                         const std::string& value);

  std::string path_;
  std::string tmp_path_;
  H5Handle file_;
  H5Handle gcpl_;  // group creation: no time stamps
  H5Handle dcpl_;  // dataset creation: no time stamps
};

// Read-only access to an HDF5 file; every failure throws cdrheo::Error with a
// message naming the file and the missing or malformed item.
class H5Reader {
 public:
  explicit H5Reader(const std::string& path);

  const std::string& path() const { return path_; }
  // True if the group or dataset exists ("/" always does).
  bool has(const std::string& path) const;
  bool has_attr(const std::string& group_or_dataset, const std::string& name) const;
  double attr_double(const std::string& group_or_dataset, const std::string& name) const;
  std::int64_t attr_int(const std::string& group_or_dataset, const std::string& name) const;
  std::string attr_string(const std::string& group_or_dataset, const std::string& name) const;

  // Datasets of any rank are returned flattened in row-major order.
  std::vector<double> read_doubles(const std::string& path) const;
  std::vector<std::int64_t> read_ints(const std::string& path) const;
  // {rows, cols} of a 2-D dataset.
  std::pair<std::size_t, std::size_t> shape2d(const std::string& path) const;
  // Shape of a dataset of any rank ({} for a scalar dataset).
  std::vector<std::size_t> shape(const std::string& path) const;

  // Listing, for tools that walk a file they did not write (report, layout check).
  enum class Kind { group, dataset, other };
  struct Member {
    std::string name;  // link name inside the group
    Kind kind;
  };
  // Members of a group, in name order.
  std::vector<Member> members(const std::string& group) const;
  // Attribute names of a group or dataset, in name order.
  std::vector<std::string> attr_names(const std::string& group_or_dataset) const;
  // True if the scalar attribute holds a string, false if it holds a number.
  bool attr_is_string(const std::string& group_or_dataset, const std::string& name) const;

 private:
  H5Handle open_object(const std::string& path) const;
  H5Handle open_attr(const std::string& object, const std::string& name) const;
  H5Handle open_dataset(const std::string& path) const;
  std::vector<hsize_t> dims(hid_t dataset) const;

  std::string path_;
  H5Handle file_;
};

}  // namespace cdrheo::io

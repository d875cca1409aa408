#include "io/h5file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "base/error.hpp"

namespace cdrheo::io {
namespace {

namespace fs = std::filesystem;

// Our one-line cdrheo::Error replaces HDF5's multi-line error stack dump.
void silence_hdf5_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

std::string quote(const std::string& s) { return "'" + s + "'"; }

// "a/b/" -> "/a/b"; "" -> "/".
std::string normalize(const std::string& path) {
  std::string p = (path.empty() || path.front() != '/') ? "/" + path : path;
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  return p;
}

std::vector<std::string> components(const std::string& normalized) {
  std::vector<std::string> out;
  std::size_t start = 1;
  while (start < normalized.size()) {
    std::size_t end = normalized.find('/', start);
    if (end == std::string::npos) end = normalized.size();
    if (end > start) out.push_back(normalized.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

H5Handle plist(hid_t cls) {
  H5Handle p(H5Pcreate(cls), H5Pclose);
  if (!p.valid()) throw Error("HDF5: cannot create a property list");
  return p;
}

// Fixed-length, NUL-terminated UTF-8 string type holding exactly `s`.
H5Handle string_type(const std::string& s) {
  H5Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  if (!t.valid() || H5Tset_size(t.get(), s.size() + 1) < 0 ||
      H5Tset_strpad(t.get(), H5T_STR_NULLTERM) < 0 || H5Tset_cset(t.get(), H5T_CSET_UTF8) < 0)
    throw Error("HDF5: cannot create a string type");
  return t;
}

}  // namespace

// ---------------------------------------------------------------- H5Writer

H5Writer::H5Writer(std::string path)
    : path_(std::move(path)), tmp_path_(path_ + ".tmp-" + std::to_string(::getpid())) {
  silence_hdf5_errors();
  const auto fail = [&](const std::string& why) {
    throw Error("cannot create HDF5 file " + quote(path_) + ": " + why);
  };
  fs::path dir = fs::path(path_).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) fail("directory " + quote(dir.string()) + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    fail("directory " + quote(dir.string()) + " is not writable");

  // Time stamps would make identical content produce different bytes.
  gcpl_ = plist(H5P_GROUP_CREATE);
  dcpl_ = plist(H5P_DATASET_CREATE);
  H5Handle fcpl = plist(H5P_FILE_CREATE);  // also governs the root group
  H5Handle fapl = plist(H5P_FILE_ACCESS);
  // Pinning the format keeps the bytes stable across HDF5 library versions.
  if (H5Pset_obj_track_times(gcpl_.get(), 0) < 0 || H5Pset_obj_track_times(dcpl_.get(), 0) < 0 ||
      H5Pset_obj_track_times(fcpl.get(), 0) < 0 ||
      H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18) < 0)
    fail("cannot set HDF5 file properties");
  file_ = H5Handle(H5Fcreate(tmp_path_.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose);
  if (!file_.valid()) fail("HDF5 cannot create " + quote(tmp_path_));
}

H5Writer::~H5Writer() {
  if (file_.valid()) {
    file_.reset();
    std::remove(tmp_path_.c_str());
  }
}

void H5Writer::commit() {
  if (!file_.valid()) throw Error("HDF5 file " + quote(path_) + " was already committed");
  gcpl_.reset();
  dcpl_.reset();
  const bool closed = file_.reset();
  std::error_code ec;
  if (closed) fs::rename(tmp_path_, path_, ec);
  if (!closed || ec) {
    std::remove(tmp_path_.c_str());
    throw Error("cannot write HDF5 file " + quote(path_) + ": " +
                (closed ? "rename failed: " + ec.message() : "closing failed"));
  }
}

hid_t H5Writer::file() const {
  if (!file_.valid()) throw Error("HDF5 file " + quote(path_) + " is already committed");
  return file_.get();
}

// Walks the path, creating missing groups one by one (not with
// H5Pset_create_intermediate_group, whose groups would carry time stamps).
H5Handle H5Writer::open_or_create_group(const std::string& group) {
  const std::string g = normalize(group);
  H5Handle cur(H5Oopen(file(), "/", H5P_DEFAULT), H5Oclose);
  for (const std::string& c : components(g)) {
    H5Handle next;
    if (H5Lexists(cur.get(), c.c_str(), H5P_DEFAULT) > 0)
      next = H5Handle(H5Oopen(cur.get(), c.c_str(), H5P_DEFAULT), H5Oclose);
    else
      next = H5Handle(H5Gcreate2(cur.get(), c.c_str(), H5P_DEFAULT, gcpl_.get(), H5P_DEFAULT),
                      H5Oclose);
    if (!next.valid())
      throw Error("cannot create group " + quote(g) + " in HDF5 file " + quote(path_));
    cur = std::move(next);
  }
  return cur;
}

void H5Writer::write_attr(hid_t obj, const std::string& where, const std::string& name,
                          hid_t mem_type, hid_t file_type, const void* value) {
  const auto fail = [&] {
    throw Error("cannot write attribute " + quote(name) + " on " + quote(where) +
                " in HDF5 file " + quote(path_));
  };
  if (H5Aexists(obj, name.c_str()) > 0 && H5Adelete(obj, name.c_str()) < 0) fail();
  H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  H5Handle a(H5Acreate2(obj, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose);
  if (!a.valid() || H5Awrite(a.get(), mem_type, value) < 0 || !a.reset()) fail();
}

void H5Writer::write_string_attr(hid_t obj, const std::string& where, const std::string& name,
                                 const std::string& value) {
  H5Handle t = string_type(value);
  write_attr(obj, where, name, t.get(), t.get(), value.c_str());
}

void H5Writer::attr(const std::string& group, const std::string& name, double value) {
  H5Handle g = open_or_create_group(group);
  write_attr(g.get(), normalize(group), name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, &value);
}

void H5Writer::attr(const std::string& group, const std::string& name, std::int64_t value) {
  H5Handle g = open_or_create_group(group);
  write_attr(g.get(), normalize(group), name, H5T_NATIVE_INT64, H5T_STD_I64LE, &value);
}

void H5Writer::attr(const std::string& group, const std::string& name, const std::string& value) {
  H5Handle g = open_or_create_group(group);
  write_string_attr(g.get(), normalize(group), name, value);
}

void H5Writer::write_dataset(const std::string& path, hid_t mem_type, const void* data,
                             const std::vector<hsize_t>& dims, const std::string& units) {
  const std::string p = normalize(path);
  const std::size_t slash = p.rfind('/');
  const std::string leaf = p.substr(slash + 1);
  if (leaf.empty()) throw Error("invalid HDF5 dataset path " + quote(path));
  H5Handle parent = open_or_create_group(p.substr(0, slash));
  if (H5Lexists(parent.get(), leaf.c_str(), H5P_DEFAULT) > 0)
    throw Error("HDF5 file " + quote(path_) + " already has " + quote(p));

  const hid_t file_type = (mem_type == H5T_NATIVE_DOUBLE) ? H5T_IEEE_F64LE : H5T_STD_I64LE;
  H5Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  H5Handle d(H5Dcreate2(parent.get(), leaf.c_str(), file_type, space.get(), H5P_DEFAULT,
                        dcpl_.get(), H5P_DEFAULT),
             H5Dclose);
  hsize_t n = 1;
  for (hsize_t k : dims) n *= k;
  // Nothing to write for an empty dataset (and data may be null).
  if (!d.valid() ||
      (n > 0 && H5Dwrite(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0))
    throw Error("cannot write dataset " + quote(p) + " to HDF5 file " + quote(path_));
  if (!units.empty()) write_string_attr(d.get(), p, "units", units);
}

void H5Writer::dataset(const std::string& path, const std::vector<double>& data,
                       const std::string& units) {
  write_dataset(path, H5T_NATIVE_DOUBLE, data.data(), {data.size()}, units);
}

void H5Writer::dataset(const std::string& path, const std::vector<std::int64_t>& data,
                       const std::string& units) {
  write_dataset(path, H5T_NATIVE_INT64, data.data(), {data.size()}, units);
}

void H5Writer::dataset2d(const std::string& path, const std::vector<double>& row_major,
                         std::size_t rows, std::size_t cols, const std::string& units) {
  if (row_major.size() != rows * cols)
    throw Error("dataset " + quote(normalize(path)) + " for HDF5 file " + quote(path_) + ": " +
                std::to_string(row_major.size()) + " values do not fill " + std::to_string(rows) +
                "x" + std::to_string(cols));
  write_dataset(path, H5T_NATIVE_DOUBLE, row_major.data(), {rows, cols}, units);
}

void H5Writer::dataset_attr(const std::string& dataset_path, const std::string& name,
                            const std::string& value) {
  const std::string p = normalize(dataset_path);
  H5Handle d(H5Dopen2(file(), p.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) throw Error("HDF5 file " + quote(path_) + " has no dataset " + quote(p));
  write_string_attr(d.get(), p, name, value);
}

// ---------------------------------------------------------------- H5Reader

H5Reader::H5Reader(const std::string& path) : path_(path) {
  silence_hdf5_errors();
  std::error_code ec;
  if (!fs::exists(path_, ec)) throw Error(quote(path_) + " does not exist");
  if (H5Fis_hdf5(path_.c_str()) <= 0) throw Error(quote(path_) + " is not an HDF5 file");
  file_ = H5Handle(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file_.valid()) throw Error("cannot open HDF5 file " + quote(path_));
}

bool H5Reader::has(const std::string& path) const {
  // H5Lexists fails (rather than returning false) when an intermediate group
  // is missing, so check each prefix in turn.
  const std::string p = normalize(path);
  std::string prefix;
  for (const std::string& c : components(p)) {
    prefix += "/" + c;
    if (H5Lexists(file_.get(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return H5Oexists_by_name(file_.get(), p.c_str(), H5P_DEFAULT) > 0;
}

H5Handle H5Reader::open_object(const std::string& path) const {
  const std::string p = normalize(path);
  if (!has(p)) throw Error(quote(path_) + " has no group or dataset " + quote(p));
  H5Handle o(H5Oopen(file_.get(), p.c_str(), H5P_DEFAULT), H5Oclose);
  if (!o.valid()) throw Error("cannot open " + quote(p) + " in " + quote(path_));
  return o;
}

bool H5Reader::has_attr(const std::string& object, const std::string& name) const {
  if (!has(object)) return false;
  H5Handle o = open_object(object);
  return H5Aexists(o.get(), name.c_str()) > 0;
}

H5Handle H5Reader::open_attr(const std::string& object, const std::string& name) const {
  H5Handle o = open_object(object);
  if (H5Aexists(o.get(), name.c_str()) <= 0)
    throw Error(quote(path_) + " has no attribute " + quote(name) + " on " +
                quote(normalize(object)));
  H5Handle a(H5Aopen(o.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
  H5Handle space(H5Aget_space(a.get()), H5Sclose);
  if (!a.valid() || H5Sget_simple_extent_npoints(space.get()) != 1)
    throw Error(quote(path_) + ": attribute " + quote(name) + " on " +
                quote(normalize(object)) + " is not a scalar");
  return a;
}

namespace {

H5T_class_t attr_class(hid_t attr) {
  H5Handle t(H5Aget_type(attr), H5Tclose);
  return H5Tget_class(t.get());
}

}  // namespace

double H5Reader::attr_double(const std::string& object, const std::string& name) const {
  H5Handle a = open_attr(object, name);
  const H5T_class_t c = attr_class(a.get());
  double v = 0;
  if ((c != H5T_FLOAT && c != H5T_INTEGER) || H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0)
    throw Error(quote(path_) + ": attribute " + quote(name) + " on " +
                quote(normalize(object)) + " is not a number");
  return v;
}

std::int64_t H5Reader::attr_int(const std::string& object, const std::string& name) const {
  H5Handle a = open_attr(object, name);
  std::int64_t v = 0;
  if (attr_class(a.get()) != H5T_INTEGER || H5Aread(a.get(), H5T_NATIVE_INT64, &v) < 0)
    throw Error(quote(path_) + ": attribute " + quote(name) + " on " +
                quote(normalize(object)) + " is not an integer");
  return v;
}

std::string H5Reader::attr_string(const std::string& object, const std::string& name) const {
  H5Handle a = open_attr(object, name);
  H5Handle type(H5Aget_type(a.get()), H5Tclose);
  const auto fail = [&] {
    throw Error(quote(path_) + ": attribute " + quote(name) + " on " +
                quote(normalize(object)) + " is not a string");
  };
  if (H5Tget_class(type.get()) != H5T_STRING) fail();
  if (H5Tis_variable_str(type.get()) > 0) {  // written by other tools, e.g. h5py
    H5Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    char* s = nullptr;
    if (H5Tset_size(mem.get(), H5T_VARIABLE) < 0 || H5Aread(a.get(), mem.get(), &s) < 0) fail();
    std::string out = s ? s : "";
    H5free_memory(s);
    return out;
  }
  std::string buf(H5Tget_size(type.get()) + 1, '\0');
  if (H5Aread(a.get(), type.get(), buf.data()) < 0) fail();
  return std::string(buf.c_str());  // cut at the NUL terminator or padding
}

H5Handle H5Reader::open_dataset(const std::string& path) const {
  const std::string p = normalize(path);
  if (!has(p)) throw Error(quote(path_) + " has no dataset " + quote(p));
  H5Handle d(H5Dopen2(file_.get(), p.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) throw Error(quote(path_) + ": " + quote(p) + " is not a dataset");
  return d;
}

std::vector<hsize_t> H5Reader::dims(hid_t dataset) const {
  H5Handle space(H5Dget_space(dataset), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> d(rank > 0 ? rank : 0);
  if (rank < 0 || H5Sget_simple_extent_dims(space.get(), d.data(), nullptr) < 0)
    throw Error("cannot read the shape of a dataset in " + quote(path_));
  return d;
}

namespace {

H5T_class_t dataset_class(hid_t d) {
  H5Handle t(H5Dget_type(d), H5Tclose);
  return H5Tget_class(t.get());
}

// Reads the whole dataset, converted by HDF5 to mem_type; false on failure.
template <class T>
bool read_all(hid_t d, hid_t mem_type, const std::vector<hsize_t>& dims, std::vector<T>& out) {
  std::size_t n = 1;
  for (hsize_t k : dims) n *= k;
  out.resize(n);
  return n == 0 || H5Dread(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0;
}

}  // namespace

std::vector<double> H5Reader::read_doubles(const std::string& path) const {
  H5Handle d = open_dataset(path);
  const std::string what = quote(path_) + ": dataset " + quote(normalize(path));
  const H5T_class_t c = dataset_class(d.get());
  std::vector<double> out;
  if ((c != H5T_FLOAT && c != H5T_INTEGER) ||
      !read_all(d.get(), H5T_NATIVE_DOUBLE, dims(d.get()), out))
    throw Error(what + " cannot be read as numbers");
  return out;
}

std::vector<std::int64_t> H5Reader::read_ints(const std::string& path) const {
  H5Handle d = open_dataset(path);
  const std::string what = quote(path_) + ": dataset " + quote(normalize(path));
  std::vector<std::int64_t> out;
  if (dataset_class(d.get()) != H5T_INTEGER ||
      !read_all(d.get(), H5T_NATIVE_INT64, dims(d.get()), out))
    throw Error(what + " cannot be read as integers");
  return out;
}

std::pair<std::size_t, std::size_t> H5Reader::shape2d(const std::string& path) const {
  H5Handle d = open_dataset(path);
  const std::vector<hsize_t> s = dims(d.get());
  if (s.size() != 2)
    throw Error(quote(path_) + ": dataset " + quote(normalize(path)) + " is not 2-D (rank " +
                std::to_string(s.size()) + ")");
  return {s[0], s[1]};
}

std::vector<std::size_t> H5Reader::shape(const std::string& path) const {
  H5Handle d = open_dataset(path);
  const std::vector<hsize_t> s = dims(d.get());
  return std::vector<std::size_t>(s.begin(), s.end());
}

std::vector<H5Reader::Member> H5Reader::members(const std::string& group) const {
  const std::string p = normalize(group);
  if (!has(p)) throw Error(quote(path_) + " has no group " + quote(p));
  H5Handle g(H5Gopen2(file_.get(), p.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) throw Error(quote(path_) + ": " + quote(p) + " is not a group");
  std::vector<Member> out;
  // H5Literate and H5L_info_t name the same version in HDF5 1.10 and later;
  // the kind comes from opening the object, which works in every version.
  auto visit = [](hid_t gid, const char* name, const H5L_info_t*, void* data) -> herr_t {
    Kind kind = Kind::other;
    H5Handle o(H5Oopen(gid, name, H5P_DEFAULT), H5Oclose);
    if (o.valid()) {
      const H5I_type_t t = H5Iget_type(o.get());
      kind = t == H5I_GROUP ? Kind::group : t == H5I_DATASET ? Kind::dataset : Kind::other;
    }
    static_cast<std::vector<Member>*>(data)->push_back({name, kind});
    return 0;
  };
  hsize_t idx = 0;
  if (H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, visit, &out) < 0)
    throw Error(quote(path_) + ": cannot list group " + quote(p));
  return out;
}

std::vector<std::string> H5Reader::attr_names(const std::string& object) const {
  H5Handle o = open_object(object);
  std::vector<std::string> out;
  auto visit = [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  hsize_t idx = 0;
  if (H5Aiterate2(o.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, visit, &out) < 0)
    throw Error(quote(path_) + ": cannot list the attributes of " + quote(normalize(object)));
  return out;
}

bool H5Reader::attr_is_string(const std::string& object, const std::string& name) const {
  H5Handle a = open_attr(object, name);
  H5Handle type(H5Aget_type(a.get()), H5Tclose);
  return H5Tget_class(type.get()) == H5T_STRING;
}

}  // namespace cdrheo::io

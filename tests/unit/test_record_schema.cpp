// The record schemas (io/record.hpp): every stored record - the shear point
// file, the incline point file, the shear checkpoint - is walked by one
// schema for writing and reading. These tests fill every field of a record
// through its own schema with values no default holds, write it, and check
// that the reader restores each stored item: read back whole, the record
// writes the same file again; read back with any one item left out, it
// writes another file (or the read fails), unless the schema declares that
// item write-only (derived, or a format constant). So a field written but not
// read back fails here, whichever record it is in.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "base/error.hpp"
#include "io/h5file.hpp"
#include "io/record.hpp"
#include "run/checkpoint.hpp"
#include "run/checkpoint_schema.hpp"
#include "run/shear_point.hpp"
#include "scene/packing.hpp"
#include "store/incline_record.hpp"
#include "store/incline_schema.hpp"
#include "store/shear_record.hpp"
#include "store/shear_schema.hpp"
#include "test_files.hpp"

namespace app = cdrheo::app;
namespace io = cdrheo::io;
namespace fs = std::filesystem;

namespace {

std::string full_path(const std::string& root, const std::string& rel) {
  return root == "/" ? "/" + rel : root + "/" + rel;
}

// A reader-like archive that sets every field it walks to the next of a
// sequence of values (1000.25, 1001.25, ... for numbers, 3 entries per
// vector, 2 per list, fresh names for map keys, booleans flipped); codec
// fields keep their value (set them by hand).
class Fill {
 public:
  static constexpr bool reading = true;
  Fill() : next_(std::make_shared<long>(0)), root_("/") {}
  Fill at(const std::string& group) const { return Fill(next_, full_path(root_, group)); }
  const std::string& root() const { return root_; }
  const std::string& file() const { return root_; }

  template <class T>
  void field(const std::string& /*path*/, T& v, const std::string& /*units*/ = "") {
    if constexpr (std::is_same_v<T, bool>)
      v = !v;
    else if constexpr (std::is_arithmetic_v<T>)
      v = number<T>();
    else if constexpr (std::is_same_v<T, std::string>)
      v = "text " + std::to_string((*next_)++);
    else {
      v.clear();
      for (int k = 0; k < 3; ++k) v.push_back(number<typename T::value_type>());
    }
  }
  template <class T, class Codec>
    requires requires(const Codec& c, const T& v) { c.encode(v); }
  void field(const std::string& /*path*/, T& v, const Codec& codec, const std::string& /*units*/ = "") {
    codec.decode(codec.encode(v), v);
  }
  template <class T>
  void derived(const std::string&, const T&, const std::string& = "") {}
  void constant(const std::string&, const std::string&, const std::string&) {}
  template <class F>
  void optional(const std::string&, bool, F&& fn) {
    fn();
  }
  template <class T, class F>
  void list(const std::string& group, std::vector<T>& v, F&& fn) {
    v.assign(2, T{});
    for (std::size_t k = 0; k < v.size(); ++k) fn(at(group + "/" + std::to_string(k)), v[k]);
  }
  template <class V>
  void keys(const std::string&, std::map<std::string, V>& m) {
    m.clear();
    for (int k = 0; k < 2; ++k) m["key" + std::to_string((*next_)++)];
  }
  template <class V, class F>
  void each(std::map<std::string, V>& m, const std::vector<std::string>& names, F&& fn) {
    m.clear();
    for (const auto& name : names) fn(name, m[name]);
  }

 private:
  Fill(std::shared_ptr<long> next, std::string root) : next_(std::move(next)), root_(std::move(root)) {}
  template <class T>
  T number() {
    const long n = 1000 + (*next_)++;
    if constexpr (std::is_floating_point_v<T>) return static_cast<T>(n) + static_cast<T>(0.25);
    return static_cast<T>(n);
  }
  std::shared_ptr<long> next_;
  std::string root_;
};

// io::H5In that leaves out one stored item (its full path: "/group/attribute"
// or "/group/dataset") and notes the items the schema only writes.
class SkipOne {
 public:
  static constexpr bool reading = true;
  SkipOne(io::H5In in, std::string skip, std::set<std::string>* write_only)
      : in_(std::move(in)), skip_(std::move(skip)), write_only_(write_only) {}
  SkipOne at(const std::string& group) const { return SkipOne(in_.at(group), skip_, write_only_); }
  const std::string& root() const { return in_.root(); }
  const std::string& file() const { return in_.file(); }

  template <class... Args>
  void field(const std::string& path, Args&&... args) {
    if (full(path) != skip_) in_.field(path, std::forward<Args>(args)...);
  }
  template <class T>
  void derived(const std::string& path, const T&, const std::string& = "") {
    write_only_->insert(full(path));
  }
  void constant(const std::string& path, const std::string& value, const std::string& what) {
    write_only_->insert(full(path));
    in_.constant(path, value, what);
  }
  template <class F>
  void optional(const std::string& path, bool written, F&& fn) {
    in_.optional(path, written, fn);
  }
  template <class T, class F>
  void list(const std::string& group, std::vector<T>& v, F&& fn) {
    if (full(group + "/count") == skip_) return;
    in_.list(group, v, [&](io::H5In sub, auto& e) { fn(SkipOne(std::move(sub), skip_, write_only_), e); });
  }
  template <class V>
  void keys(const std::string& path, std::map<std::string, V>& m) {
    if (full(path) != skip_) in_.keys(path, m);
  }
  template <class V, class F>
  void each(std::map<std::string, V>& m, const std::vector<std::string>& names, F&& fn) {
    in_.each(m, names, fn);
  }

 private:
  std::string full(const std::string& rel) const { return full_path(in_.root(), rel); }
  io::H5In in_;
  std::string skip_;
  std::set<std::string>* write_only_;
};

std::string hex(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

// Every attribute of a group and every dataset (with its attributes) of a
// file, by full path, with its value as exact text.
void collect(const io::H5Reader& h5, const std::string& group, std::map<std::string, std::string>& out) {
  const auto attrs = [&](const std::string& object, const std::string& prefix) {
    for (const auto& name : h5.attr_names(object))
      out[prefix + name] =
          h5.attr_is_string(object, name) ? "'" + h5.attr_string(object, name) + "'" : hex(h5.attr_double(object, name));
  };
  attrs(group, full_path(group, ""));
  for (const auto& m : h5.members(group)) {
    const std::string p = full_path(group, m.name);
    if (m.kind == io::H5Reader::Kind::group) {
      collect(h5, p, out);
    } else {
      std::string text;
      for (double v : h5.read_doubles(p)) text += hex(v) + " ";
      out[p] = text;
      attrs(p, p + "@");
    }
  }
}

std::map<std::string, std::string> contents(const std::string& file) {
  std::map<std::string, std::string> out;
  collect(io::H5Reader(file), "/", out);
  return out;
}

// Items of a (the stored value of every field and derived item, not the
// attributes of datasets) whose value differs in b, or that only one holds.
std::vector<std::string> differences(const std::map<std::string, std::string>& a,
                                     const std::map<std::string, std::string>& b) {
  std::vector<std::string> d;
  for (const auto& [k, v] : a)
    if (!b.count(k) || b.at(k) != v) d.push_back(k);
  for (const auto& [k, v] : b)
    if (!a.count(k)) d.push_back(k);
  return d;
}

// The check of the header comment for a record R walked by `schema`, filled
// by Fill and then made consistent by `fixup` (codec fields, indices). The
// record's public writer and reader (save, load) must store and restore the
// same items as the schema: nothing written or read beside it.
template <class R, class Schema, class Fixup, class Save, class Load>
void expect_every_item_restored(const std::string& name, Schema schema, Fixup fixup, Save public_save,
                                Load public_load) {
  const fs::path dir = cdrheo::test_files::fresh_temp_dir("record-" + name);
  const auto save = [&](const R& r, const fs::path& path) {
    io::H5Writer h5(path.string());
    schema(io::H5Out(h5), r);
    h5.commit();
  };
  const auto reload = [&](const std::string& skip, std::set<std::string>& write_only) {
    R back;
    const io::H5Reader h5((dir / "a.h5").string());
    schema(SkipOne(io::H5In(h5), skip, &write_only), back);
    return back;
  };
  R r;
  schema(Fill(), r);
  fixup(r);
  save(r, dir / "a.h5");
  const auto stored = contents((dir / "a.h5").string());

  public_save((dir / "p.h5").string(), r);
  for (const auto& item : differences(stored, contents((dir / "p.h5").string())))
    ADD_FAILURE() << name << ": the public writer and the schema differ in " << item;
  save(public_load((dir / "a.h5").string(), r), dir / "p.h5");
  for (const auto& item : differences(stored, contents((dir / "p.h5").string())))
    ADD_FAILURE() << name << ": " << item << " does not come back through the public reader";

  std::set<std::string> write_only;
  save(reload("", write_only), dir / "b.h5");
  EXPECT_TRUE(cdrheo::test_files::slurp((dir / "b.h5").string()) == cdrheo::test_files::slurp((dir / "a.h5").string()))
      << name << ": read back and written again, the file has other bytes";
  for (const auto& item : differences(stored, contents((dir / "b.h5").string())))
    ADD_FAILURE() << name << ": " << item << " does not come back on read";

  std::size_t restored = 0;
  for (const auto& [item, value] : stored) {
    if (item.find('@') != std::string::npos || write_only.count(item)) continue;  // a dataset's units; write-only
    std::set<std::string> ignored;
    try {
      save(reload(item, ignored), dir / "c.h5");
    } catch (const cdrheo::Error&) {
      ++restored;  // the reader needs it
      continue;
    }
    const auto d = differences(stored, contents((dir / "c.h5").string()));
    if (d.empty())
      ADD_FAILURE() << name << ": " << item << " is written but not read back";
    else
      ++restored;
  }
  for (const auto& item : write_only) EXPECT_TRUE(stored.count(item)) << name << ": write-only " << item << " not stored";
  EXPECT_GT(restored, 10u) << name;
  std::printf("[ record   ] %s: %zu stored items, %zu restored by the reader, %zu write-only\n", name.c_str(),
              stored.size(), restored, write_only.size());
  fs::remove_all(dir);
}

}  // namespace

TEST(RecordSchema, ShearPointFileRestoresEveryField) {
  expect_every_item_restored<app::ShearPointResult>(
      "shear-point", [](auto&& a, auto& r) { app::shear_point_file_fields(a, r); }, [](app::ShearPointResult&) {},
      app::save_point, [](const std::string& file, const app::ShearPointResult&) { return app::load_point(file); });
}

TEST(RecordSchema, InclinePointFileRestoresEveryField) {
  expect_every_item_restored<app::InclineResult>(
      "incline-point", [](auto&& a, auto& r) { app::incline_file_fields(a, r); },
      [](app::InclineResult& r) {
        r.status = app::FlowStatus::drifting;              // a codec field: Fill keeps the default
        r.snapshot.inv_m[1] = r.snapshot.inv_I[1] = 0.0;  // a base grain (snapshot/fixed)
      },
      app::save_incline_result,
      [](const std::string& file, const app::InclineResult& r) { return app::load_incline_result(file, r.point); });
}

TEST(RecordSchema, CheckpointRestoresEveryField) {
  expect_every_item_restored<app::ShearCheckpoint>(
      "checkpoint", [](auto&& a, auto& c) { app::checkpoint_fields(a, c); },
      [](app::ShearCheckpoint& c) {  // contacts between the 3 grains, a schedule of 2 classes in 1 phase
        c.sim.ci = {0, 1, 2};
        c.sim.cj = {1, 2, 0};
        c.sim.class_begin = {0, 1, 3};
        c.sim.phase_begin = {0, 2};
      },
      app::save_checkpoint, [](const std::string& file, const app::ShearCheckpoint&) { return app::load_checkpoint(file); });
}

// The public writers and readers walk the same schemas: a computed shear
// point, a checkpoint of a running shear and a filled incline point read
// back and written again give the same bytes.
TEST(RecordSchema, PublicWritersAndReadersRoundTrip) {
  using cdrheo::test_files::slurp;
  const fs::path dir = cdrheo::test_files::fresh_temp_dir("record-public");
  const std::string a = (dir / "a.h5").string(), b = (dir / "b.h5").string();
  app::ShearPoint pt;
  pt.n = 100;
  pt.nu = 0.78;
  pt.strain = 0.1;
  pt.avg_from = 0.02;
  pt.snapshots = 2;
  pt.shear.mu = 0.4;
  const app::ShearPointResult r = app::run_shear_point(pt, "schema", true);
  app::save_point(a, r);
  app::save_point(b, app::load_point(a));
  EXPECT_TRUE(slurp(a) == slurp(b)) << "shear point: other bytes when read back and written again";

  cdrheo::Packing pk = cdrheo::make_packing(100, 0.8, cdrheo::Material{}, 3);
  cdrheo::ShearParams p;
  p.mu = 0.4;
  cdrheo::SimpleShear sim(p, pk.grains, pk.cell);
  for (int k = 0; k < 50; ++k) sim.step();
  app::ShearCheckpoint c;
  c.key = "a run";
  c.sim = sim.save_state();
  c.snapshots = r.snapshots;
  c.capped = 3;
  app::save_checkpoint(a, c);
  app::save_checkpoint(b, app::load_checkpoint(a));
  EXPECT_TRUE(slurp(a) == slurp(b)) << "checkpoint: other bytes when read back and written again";

  app::InclineResult inc;
  app::incline_file_fields(Fill(), inc);
  inc.snapshot.inv_m[0] = inc.snapshot.inv_I[0] = 0.0;
  app::save_incline_result(a, inc);
  const app::InclineResult back = app::load_incline_result(a, inc.point);
  EXPECT_TRUE(back.from_cache);
  EXPECT_EQ(back.snapshot.inv_m, inc.snapshot.inv_m);
  app::save_incline_result(b, back);
  EXPECT_TRUE(slurp(a) == slurp(b)) << "incline point: other bytes when read back and written again";
  fs::remove_all(dir);
}

// The writer refuses a map whose entries are not the schema's list, and a
// map key that the reader could not split back.
TEST(RecordSchema, WriterRefusesEntriesOutsideTheSchema) {
  const fs::path dir = cdrheo::test_files::fresh_temp_dir("record-refuse");
  app::ShearPointResult r;
  app::shear_point_file_fields(Fill(), r);
  r.steady["extra"] = r.steady.begin()->second;
  EXPECT_THROW(app::save_point((dir / "a.h5").string(), r), cdrheo::Error);
  r.steady.erase("extra");
  r.steady.erase(r.steady.begin());
  EXPECT_THROW(app::save_point((dir / "b.h5").string(), r), cdrheo::Error);
  app::InclineResult inc;
  inc.bulk["two words"] = {1, 0, 1, 1};
  EXPECT_THROW(app::save_incline_result((dir / "c.h5").string(), inc), cdrheo::Error);
  // A file of another kind is not a checkpoint.
  app::save_incline_result((dir / "d.h5").string(), app::InclineResult{});
  try {
    app::load_checkpoint((dir / "d.h5").string());
    FAIL() << "an incline point file was taken for a checkpoint";
  } catch (const cdrheo::Error& e) {
    EXPECT_NE(std::string(e.what()).find("is not a cdrheo shear checkpoint"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

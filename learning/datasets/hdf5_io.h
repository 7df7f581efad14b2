#pragma once
// The HDF5 C API with checked calls, for learning/datasets' own files only: every failure becomes a
// core::RuntimeError naming the file and object, with HDF5's most specific reason appended.

#include <hdf5.h>

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"

namespace anyact::learning::hdf5 {

// The deepest (most specific) message on HDF5's error stack, then clears the stack.
std::string Hdf5Detail();

// An HDF5 call failed: the message plus HDF5's own reason.
template <typename... Args>
[[noreturn]] void Fail(fmt::format_string<Args...> f, Args&&... args) {
  throw core::RuntimeError(fmt::format(f, std::forward<Args>(args)...) + Hdf5Detail());
}
// The file is readable but not in the layout.
template <typename... Args>
[[noreturn]] void Malformed(fmt::format_string<Args...> f, Args&&... args) {
  throw core::RuntimeError(fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
void Require(bool ok, fmt::format_string<Args...> f, Args&&... args) {
  if (!ok) throw std::invalid_argument(fmt::format(f, std::forward<Args>(args)...));
}

// Owns one HDF5 id; H5Idec_ref releases any kind (file, group, dataset, type, space, plist).
class Handle {
 public:
  explicit Handle(hid_t id = -1) : id_(id) {}
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, -1)) {}
  Handle& operator=(Handle&& other) noexcept {
    std::swap(id_, other.id_);
    return *this;
  }
  ~Handle() { Reset(); }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }
  herr_t Reset() { return id_ >= 0 && H5Idec_ref(std::exchange(id_, -1)) < 0 ? -1 : 0; }

 private:
  hid_t id_;
};

// Collects the names H5Literate / H5Aiterate2 visit.
template <typename Info>
herr_t CollectName(hid_t, const char* name, const Info*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(name);
  return 0;
}

// Takes ownership of a new id, or throws when the call that should have made it failed.
Handle Own(hid_t id, const std::string& what);

bool Exists(hid_t loc, const std::string& name, const std::string& where);

Handle Utf8Type();

// Replaces a scalar attribute (data's total is rewritten after every demo).
void WriteAttr(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type,
               const void* value, const std::string& where);

// IEEE binary16, which h5py reads as numpy float16; HDF5 converts float32 to and from it.
Handle HalfType();

// Variable-length UTF-8, which h5py reads back as str.
void WriteString(hid_t obj, const std::string& name, const std::string& value,
                 const std::string& where);

// Writes a dataset; frames get one chunk per step so a reader can decode one frame at a time.
void WriteArray(hid_t loc, const std::string& name, std::vector<hsize_t> dims, hid_t file_type,
                hid_t mem_type, const void* buffer, bool frame_chunks, const std::string& where);

// Opens a single-valued attribute, or returns an empty handle when there is none.
Handle OpenAttr(hid_t obj, const std::string& name, const std::string& where);

// Reads variable-length (h5py's str) and fixed-length (numpy bytes) strings alike.
std::optional<std::string> ReadString(hid_t obj, const std::string& name, const std::string& where);

// Every string attribute except the reserved ones (which have their own fields).
std::map<std::string, std::string> ReadStringAttrs(hid_t obj, const std::set<std::string>& skip,
                                                   const std::string& where);

// demo_<n> links under data in numeric order, the order robomimic's int(name[5:]) sort gives.
std::vector<std::pair<uint64_t, std::string>> ListDemos(hid_t data, const std::string& path);

// The names of a group's links, in HDF5's name order.
std::vector<std::string> ListNames(hid_t group, const std::string& where);

// Tells apart the ways opening fails: missing, not HDF5, truncated or otherwise corrupt.
Handle OpenFile(const std::string& path, unsigned flags);

Handle OpenData(hid_t file, const std::string& path);

// Reads a numeric attribute, converted by HDF5 to T (h5py may have stored int64, float64, bool).
template <typename T>
std::optional<T> ReadNumber(hid_t obj, const std::string& name, hid_t mem_type,
                            const std::string& where) {
  const Handle attr = OpenAttr(obj, name, where);
  if (!attr.ok()) return std::nullopt;
  const Handle type(H5Aget_type(attr.get()));
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_INTEGER && cls != H5T_FLOAT && cls != H5T_ENUM) {
    Malformed("{}: attribute '{}' is not a number", where, name);
  }
  T value{};
  if (H5Aread(attr.get(), mem_type, &value) < 0) {
    Fail("{}: cannot read attribute '{}'", where, name);
  }
  return value;
}

// Reads a numeric dataset whose first dimension is num_samples and returns its shape; an
// optional one that is absent gives an empty shape.
template <typename T>
std::vector<hsize_t> ReadArray(hid_t loc, const std::string& name, int rank, int64_t rows,
                               hid_t mem_type, bool required, const std::string& where,
                               std::vector<T>* out) {
  const std::string at = where + "/" + name;
  if (!Exists(loc, name, where)) {
    if (required) Malformed("{}: dataset '{}' is missing", where, name);
    return {};
  }
  const Handle set = Own(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), at + ": cannot open dataset");
  const Handle space(H5Dget_space(set.get()));
  const Handle type(H5Dget_type(set.get()));
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_INTEGER && cls != H5T_FLOAT) Malformed("{}: is not numeric", at);
  const int actual_rank = H5Sget_simple_extent_ndims(space.get());
  if (actual_rank != rank) Malformed("{}: has rank {}, {} expected", at, actual_rank, rank);
  std::vector<hsize_t> dims(rank);
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  if (dims[0] != static_cast<hsize_t>(rows)) {
    Malformed("{}: has {} rows, num_samples is {}", at, dims[0], rows);
  }
  uint64_t count = 1;
  for (hsize_t d : dims) {
    if (d > INT_MAX || __builtin_mul_overflow(count, d, &count)) Malformed("{}: too large", at);
  }
  out->resize(count);
  if (count > 0 && H5Dread(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out->data()) < 0) {
    Fail("{}: cannot read", at);
  }
  return dims;
}

}  // namespace anyact::learning::hdf5

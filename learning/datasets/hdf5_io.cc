#include "learning/datasets/hdf5_io.h"

#include <algorithm>
#include <climits>
#include <cstring>
#include <filesystem>

namespace anyact::learning::hdf5 {
namespace {

// After a failed write (a full disk) HDF5 keeps a dataset it could not close, and its own exit
// handler crashes on it, turning a clear error into a segfault. Every writer closes its file
// itself, so that handler has nothing to do: it is never registered (before any HDF5 call).
[[maybe_unused]] const bool kNoExitHandler = H5dont_atexit() >= 0;

}  // namespace

// The deepest (most specific) message on HDF5's error stack, then clears the stack.
std::string Hdf5Detail() {
  std::string deepest;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t* err, void* out) -> herr_t {
        if (err->desc != nullptr && *err->desc != '\0') *static_cast<std::string*>(out) = err->desc;
        return 0;
      },
      &deepest);
  H5Eclear2(H5E_DEFAULT);
  return deepest.empty() ? "" : " (HDF5: " + deepest + ")";
}

// Takes ownership of a new id, or throws when the call that should have made it failed.
Handle Own(hid_t id, const std::string& what) {
  if (id < 0) Fail("{}", what);
  return Handle(id);
}

bool Exists(hid_t loc, const std::string& name, const std::string& where) {
  const htri_t exists = H5Lexists(loc, name.c_str(), H5P_DEFAULT);
  if (exists < 0) Fail("{}: cannot look up '{}'", where, name);
  return exists > 0;
}

Handle Utf8Type() {
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

// Replaces a scalar attribute (data's total is rewritten after every demo).
void WriteAttr(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type,
               const void* value, const std::string& where) {
  const htri_t exists = H5Aexists(obj, name.c_str());
  if (exists < 0 || (exists > 0 && H5Adelete(obj, name.c_str()) < 0)) {
    Fail("{}: cannot replace attribute '{}'", where, name);
  }
  const Handle space(H5Screate(H5S_SCALAR));
  Handle attr(H5Acreate2(obj, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.ok() || H5Awrite(attr.get(), mem_type, value) < 0 || attr.Reset() < 0) {
    Fail("{}: cannot write attribute '{}'", where, name);
  }
}

// Sign bit 15, exponent 10..14, mantissa 0..9.
Handle HalfType() {
  const Handle t = Own(H5Tcopy(H5T_IEEE_F32LE), "half float type");
  if (H5Tset_fields(t.get(), 15, 10, 5, 0, 10) < 0 || H5Tset_precision(t.get(), 16) < 0 ||
      H5Tset_size(t.get(), 2) < 0 || H5Tset_ebias(t.get(), 15) < 0) {
    Fail("cannot define the half float type");
  }
  return Own(H5Tcopy(t.get()), "half float type");
}

// Variable-length UTF-8, which h5py reads back as str.
void WriteString(hid_t obj, const std::string& name, const std::string& value,
                 const std::string& where) {
  const Handle type = Utf8Type();
  const char* text = value.c_str();
  WriteAttr(obj, name, type.get(), type.get(), &text, where);
}

// Writes a dataset; frames get one chunk per step so a reader can decode one frame at a time.
void WriteArray(hid_t loc, const std::string& name, std::vector<hsize_t> dims, hid_t file_type,
                hid_t mem_type, const void* buffer, bool frame_chunks, const std::string& where) {
  const std::string at = where + "/" + name;
  const Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  const Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  // Chunks may not exceed a fixed extent, so an empty (T = 0) dataset stays contiguous.
  if (frame_chunks && dims[0] > 0) {
    std::vector<hsize_t> chunk = dims;
    chunk[0] = 1;
    if (H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()) < 0 ||
        H5Pset_deflate(dcpl.get(), 4) < 0) {
      Fail("{}: cannot set chunking and gzip", at);
    }
  }
  Handle set = Own(
      H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
      at + ": cannot create dataset");
  const bool empty = std::find(dims.begin(), dims.end(), 0) != dims.end();
  if (!empty && H5Dwrite(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer) < 0) {
    Fail("{}: cannot write dataset", at);
  }
  if (set.Reset() < 0) Fail("{}: cannot close dataset", at);
}

// Opens a single-valued attribute, or returns an empty handle when there is none.
Handle OpenAttr(hid_t obj, const std::string& name, const std::string& where) {
  const htri_t exists = H5Aexists(obj, name.c_str());
  if (exists < 0) Fail("{}: cannot look up attribute '{}'", where, name);
  if (exists == 0) return Handle();
  Handle attr = Own(H5Aopen(obj, name.c_str(), H5P_DEFAULT),
                    fmt::format("{}: cannot open attribute '{}'", where, name));
  const Handle space(H5Aget_space(attr.get()));
  if (H5Sget_simple_extent_npoints(space.get()) != 1) {
    Malformed("{}: attribute '{}' is not a single value", where, name);
  }
  return attr;
}

// Reads variable-length (h5py's str) and fixed-length (numpy bytes) strings alike.
std::optional<std::string> ReadString(hid_t obj, const std::string& name,
                                      const std::string& where) {
  const Handle attr = OpenAttr(obj, name, where);
  if (!attr.ok()) return std::nullopt;
  const Handle type(H5Aget_type(attr.get()));
  if (H5Tget_class(type.get()) != H5T_STRING) {
    Malformed("{}: attribute '{}' is not a string", where, name);
  }
  std::string value;
  if (H5Tis_variable_str(type.get()) > 0) {
    const Handle mem = Utf8Type();
    H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
    char* text = nullptr;
    if (H5Aread(attr.get(), mem.get(), &text) < 0) {
      Fail("{}: cannot read attribute '{}'", where, name);
    }
    value = text != nullptr ? text : "";
    H5free_memory(text);
    return value;
  }
  const size_t size = H5Tget_size(type.get());
  value.resize(size);
  if (H5Aread(attr.get(), type.get(), value.data()) < 0) {
    Fail("{}: cannot read attribute '{}'", where, name);
  }
  value.resize(strnlen(value.data(), size));
  if (H5Tget_strpad(type.get()) == H5T_STR_SPACEPAD) value.erase(value.find_last_not_of(' ') + 1);
  return value;
}

// Every string attribute except the reserved ones (which have their own fields).
std::map<std::string, std::string> ReadStringAttrs(hid_t obj, const std::set<std::string>& skip,
                                                   const std::string& where) {
  std::vector<std::string> names;
  hsize_t position = 0;
  const herr_t status =
      H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_NATIVE, &position, CollectName<H5A_info_t>, &names);
  if (status < 0) Fail("{}: cannot list attributes", where);
  std::map<std::string, std::string> values;
  for (const std::string& name : names) {
    const Handle attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT));
    const Handle type(H5Aget_type(attr.get()));
    if (skip.count(name) > 0 || H5Tget_class(type.get()) != H5T_STRING) continue;
    values[name] = ReadString(obj, name, where).value_or("");
  }
  return values;
}

std::vector<std::string> ListNames(hid_t group, const std::string& where) {
  std::vector<std::string> names;
  hsize_t position = 0;
  const herr_t status =
      H5Literate(group, H5_INDEX_NAME, H5_ITER_NATIVE, &position, CollectName<H5L_info_t>, &names);
  if (status < 0) Fail("{}: cannot list its members", where);
  return names;
}

// demo_<n> links under data in numeric order, the order robomimic's int(name[5:]) sort gives.
std::vector<std::pair<uint64_t, std::string>> ListDemos(hid_t data, const std::string& path) {
  std::vector<std::pair<uint64_t, std::string>> demos;
  for (const std::string& name : ListNames(data, path + ": group 'data'")) {
    const bool numbered =
        name.size() > 5 && name.size() <= 5 + 18 && name.rfind("demo_", 0) == 0 &&
        std::all_of(name.begin() + 5, name.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (numbered) demos.emplace_back(std::stoull(name.substr(5)), name);
  }
  std::sort(demos.begin(), demos.end());
  return demos;
}

// Tells apart the ways opening fails: missing, not HDF5, truncated or otherwise corrupt.
Handle OpenFile(const std::string& path, unsigned flags) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // no stack dumps on stderr: we report errors
  std::error_code error;
  if (!std::filesystem::exists(path, error)) Malformed("{}: no such file", path);
  if (!std::filesystem::is_regular_file(path, error)) Malformed("{}: not a regular file", path);
  const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
  if (is_hdf5 < 0) Fail("{}: cannot read", path);
  if (is_hdf5 == 0) Malformed("{}: not an HDF5 file", path);
  return Own(H5Fopen(path.c_str(), flags, H5P_DEFAULT),
             path + ": cannot open HDF5 file (truncated or corrupt?)");
}

Handle OpenData(hid_t file, const std::string& path) {
  if (!Exists(file, "data", path)) {
    Malformed("{}: no 'data' group (not a robomimic/LIBERO dataset)", path);
  }
  return Own(H5Gopen2(file, "data", H5P_DEFAULT), path + ": cannot open 'data' as a group");
}

}  // namespace anyact::learning::hdf5

// HDF5 C API underneath. Every call's status is checked and turned into an exception naming the
// file and the object, with the most specific message from HDF5's error stack appended.

#include "learning/datasets/hdf5_dataset.h"

#include <hdf5.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "core/error.h"
#include "core/log.h"

namespace anyact::learning {
namespace {

// Attributes the layout itself uses; user attributes may not shadow them.
const std::set<std::string> kDemoReserved = {"num_samples",   "instruction",     "embodiment",
                                             "embodiment_id", "control_rate_hz", "success",
                                             "camera"};
const std::set<std::string> kFileReserved = {"total"};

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

// Takes ownership of a new id, or throws when the call that should have made it failed.
Handle Own(hid_t id, const std::string& what) {
  if (id < 0) Fail("{}", what);
  return Handle(id);
}

// Collects the names H5Literate / H5Aiterate2 visit.
template <typename Info>
herr_t CollectName(hid_t, const char* name, const Info*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(name);
  return 0;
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

// demo_<n> links under data in numeric order, the order robomimic's int(name[5:]) sort gives.
std::vector<std::pair<uint64_t, std::string>> ListDemos(hid_t data, const std::string& path) {
  std::vector<std::string> names;
  hsize_t position = 0;
  const herr_t status =
      H5Literate(data, H5_INDEX_NAME, H5_ITER_NATIVE, &position, CollectName<H5L_info_t>, &names);
  if (status < 0) Fail("{}: cannot list group 'data'", path);
  std::vector<std::pair<uint64_t, std::string>> demos;
  for (const std::string& name : names) {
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

// "frames has 100 bytes, num_steps 2 x 16 x 12 x 3 = 1152 expected" when the count is wrong.
void CheckCount(const std::string& where, const std::string& field, size_t actual,
                const std::string& unit, const std::vector<std::pair<std::string, int>>& factors) {
  uint64_t expected = 1;
  bool overflow = false;
  std::string product;
  for (const auto& [label, value] : factors) {
    product += fmt::format("{}{}{}{}", product.empty() ? "" : " x ", label,
                           label.empty() ? "" : " ", value);
    overflow |= __builtin_mul_overflow(expected, static_cast<uint64_t>(value), &expected);
  }
  Require(!overflow && actual == expected, "{}: {} has {} {}, {} = {} expected", where, field,
          actual, unit, product, overflow ? "(overflow)" : std::to_string(expected));
}

// HDF5 strings end at a NUL, and the layout's own attributes may not be shadowed.
void CheckText(const std::string& where, const std::string& field, const std::string& text) {
  Require(text.find('\0') == std::string::npos, "{}: {} contains a NUL byte", where, field);
}
void CheckAttributes(const std::string& where, const std::map<std::string, std::string>& attrs,
                     const std::set<std::string>& reserved) {
  for (const auto& [key, value] : attrs) {
    Require(!key.empty(), "{}: attribute with an empty name", where);
    Require(reserved.count(key) == 0, "{}: attribute '{}' is reserved by the layout", where, key);
    CheckText(where, "attribute name '" + key + "'", key);
    CheckText(where, "attribute '" + key + "'", value);
  }
}

void Validate(const Demo& d, const std::string& where) {
  Require(d.num_steps >= 0, "{}: num_steps is {}, < 0", where, d.num_steps);
  Require(d.height >= 0 && d.width >= 0 && (d.height > 0) == (d.width > 0),
          "{}: height x width is {} x {}; both must be 0 (no frames) or both positive", where,
          d.height, d.width);
  Require(d.proprio_dim >= 0, "{}: proprio_dim is {}, < 0", where, d.proprio_dim);
  Require(d.action_dim > 0, "{}: action_dim is {}, must be > 0", where, d.action_dim);
  Require(!d.camera.empty() && d.camera.find('/') == std::string::npos,
          "{}: camera '{}' must be non-empty and contain no '/'", where, d.camera);
  CheckCount(where, "frames", d.frames.size(), "bytes",
             {{"num_steps", d.num_steps}, {"", d.height}, {"", d.width}, {"", 3}});
  CheckCount(where, "proprio", d.proprio.size(), "values",
             {{"num_steps", d.num_steps}, {"proprio_dim", d.proprio_dim}});
  CheckCount(where, "actions", d.actions.size(), "values",
             {{"num_steps", d.num_steps}, {"action_dim", d.action_dim}});
  CheckText(where, "instruction", d.instruction);
  CheckText(where, "embodiment", d.embodiment);
  CheckText(where, "camera", d.camera);
  CheckAttributes(where, d.attributes, kDemoReserved);
}

void WriteDemo(hid_t group, const Demo& d, const std::string& where) {
  const int64_t steps = d.num_steps;
  const uint8_t success = d.success ? 1 : 0;
  WriteAttr(group, "num_samples", H5T_STD_I64LE, H5T_NATIVE_INT64, &steps, where);
  WriteString(group, "instruction", d.instruction, where);
  WriteString(group, "embodiment", d.embodiment, where);
  WriteAttr(group, "embodiment_id", H5T_STD_U32LE, H5T_NATIVE_UINT32, &d.embodiment_id, where);
  WriteAttr(group, "control_rate_hz", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, &d.control_rate_hz, where);
  WriteAttr(group, "success", H5T_STD_U8LE, H5T_NATIVE_UINT8, &success, where);
  WriteString(group, "camera", d.camera, where);
  for (const auto& [key, value] : d.attributes) WriteString(group, key, value, where);

  const auto t = static_cast<hsize_t>(d.num_steps);
  WriteArray(group, "actions", {t, static_cast<hsize_t>(d.action_dim)}, H5T_IEEE_F32LE,
             H5T_NATIVE_FLOAT, d.actions.data(), false, where);
  const Handle obs = Own(H5Gcreate2(group, "obs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         where + ": cannot create group 'obs'");
  if (d.proprio_dim > 0) {
    WriteArray(obs.get(), "proprio", {t, static_cast<hsize_t>(d.proprio_dim)}, H5T_IEEE_F32LE,
               H5T_NATIVE_FLOAT, d.proprio.data(), false, where + "/obs");
  }
  if (d.height > 0 && d.width > 0) {
    WriteArray(obs.get(), d.camera + "_rgb",
               {t, static_cast<hsize_t>(d.height), static_cast<hsize_t>(d.width), 3}, H5T_STD_U8LE,
               H5T_NATIVE_UINT8, d.frames.data(), true, where + "/obs");
  }
}

}  // namespace

struct DatasetWriter::State {
  std::string path;
  Handle file;
  Handle data;
  int size = 0;
  uint64_t next_index = 0;  // after the highest demo_<n>, so gaps never cause a clash
  int64_t total = 0;
};

DatasetWriter::DatasetWriter(std::unique_ptr<State> state) : state_(std::move(state)) {}
DatasetWriter::DatasetWriter(DatasetWriter&& other) noexcept = default;

DatasetWriter& DatasetWriter::operator=(DatasetWriter&& other) noexcept {
  if (this != &other) {
    DatasetWriter old(std::move(*this));  // closes (and logs a failure of) the file held so far
    state_ = std::move(other.state_);
  }
  return *this;
}

DatasetWriter::~DatasetWriter() {
  try {
    Close();
  } catch (const std::exception& e) {
    core::LogError("{}", e.what());
  }
}

DatasetWriter DatasetWriter::Create(const std::string& path,
                                    const std::map<std::string, std::string>& attributes) {
  CheckAttributes(path + ": data", attributes, kFileReserved);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // no stack dumps on stderr: we report errors
  auto s = std::make_unique<State>();
  s->path = path;
  s->file = Own(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                path + ": cannot create HDF5 file");
  s->data = Own(H5Gcreate2(s->file.get(), "data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                path + ": cannot create group 'data'");
  WriteAttr(s->data.get(), "total", H5T_STD_I64LE, H5T_NATIVE_INT64, &s->total, path + ": data");
  for (const auto& [key, value] : attributes) {
    WriteString(s->data.get(), key, value, path + ": data");
  }
  if (H5Fflush(s->file.get(), H5F_SCOPE_LOCAL) < 0) Fail("{}: cannot flush", path);
  return DatasetWriter(std::move(s));
}

DatasetWriter DatasetWriter::Append(const std::string& path) {
  auto s = std::make_unique<State>();
  s->path = path;
  s->file = OpenFile(path, H5F_ACC_RDWR);
  s->data = OpenData(s->file.get(), path);
  for (const auto& [number, name] : ListDemos(s->data.get(), path)) {
    const std::string where = path + ": data/" + name;
    const Handle group =
        Own(H5Gopen2(s->data.get(), name.c_str(), H5P_DEFAULT), where + ": cannot open group");
    const auto steps = ReadNumber<int64_t>(group.get(), "num_samples", H5T_NATIVE_INT64, where);
    if (!steps) Malformed("{}: attribute 'num_samples' is missing", where);
    s->total += *steps;
    s->size += 1;
    s->next_index = number + 1;
  }
  return DatasetWriter(std::move(s));
}

void DatasetWriter::Write(const Demo& demo) {
  if (!state_) throw std::logic_error("DatasetWriter::Write on a closed writer");
  State& s = *state_;
  const std::string name = "demo_" + std::to_string(s.next_index);
  const std::string where = s.path + ": data/" + name;
  Validate(demo, where);
  Handle group = Own(H5Gcreate2(s.data.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     where + ": cannot create group");
  try {
    WriteDemo(group.get(), demo, where);
  } catch (...) {
    // A half-written demo would fail every later Read of it; drop it so the file stays usable.
    group.Reset();
    H5Ldelete(s.data.get(), name.c_str(), H5P_DEFAULT);
    H5Eclear2(H5E_DEFAULT);
    throw;
  }
  group.Reset();
  s.size += 1;
  s.next_index += 1;
  s.total += demo.num_steps;
  WriteAttr(s.data.get(), "total", H5T_STD_I64LE, H5T_NATIVE_INT64, &s.total, s.path + ": data");
  if (H5Fflush(s.file.get(), H5F_SCOPE_LOCAL) < 0) Fail("{}: cannot flush", s.path);
}

int DatasetWriter::size() const { return state_ ? state_->size : 0; }

void DatasetWriter::Close() {
  if (!state_) return;
  const std::unique_ptr<State> s = std::move(state_);
  s->data.Reset();
  if (H5Fflush(s->file.get(), H5F_SCOPE_LOCAL) < 0 || s->file.Reset() < 0) {
    Fail("{}: cannot flush and close", s->path);
  }
}

struct DatasetReader::State {
  std::string path;
  Handle file;
  Handle data;
  std::vector<std::string> names;  // demo groups in numeric order
  std::map<std::string, std::string> attributes;
};

DatasetReader::DatasetReader(std::unique_ptr<State> state) : state_(std::move(state)) {}
DatasetReader::DatasetReader(DatasetReader&& other) noexcept = default;
DatasetReader& DatasetReader::operator=(DatasetReader&& other) noexcept = default;
DatasetReader::~DatasetReader() = default;

DatasetReader DatasetReader::Open(const std::string& path) {
  auto s = std::make_unique<State>();
  s->path = path;
  s->file = OpenFile(path, H5F_ACC_RDONLY);
  s->data = OpenData(s->file.get(), path);
  for (auto& [number, name] : ListDemos(s->data.get(), path)) s->names.push_back(name);
  s->attributes = ReadStringAttrs(s->data.get(), kFileReserved, path + ": data");
  return DatasetReader(std::move(s));
}

int DatasetReader::size() const { return state_ ? static_cast<int>(state_->names.size()) : 0; }

std::map<std::string, std::string> DatasetReader::attributes() const {
  return state_ ? state_->attributes : std::map<std::string, std::string>{};
}

Demo DatasetReader::Read(int index) const {
  if (!state_) throw std::logic_error("DatasetReader::Read on a moved-from reader");
  if (index < 0 || index >= size()) {
    throw std::out_of_range(fmt::format("{}: demo index {} out of range, the file has {} demos",
                                        state_->path, index, size()));
  }
  const std::string& name = state_->names[index];
  const std::string where = state_->path + ": data/" + name;
  const Handle group =
      Own(H5Gopen2(state_->data.get(), name.c_str(), H5P_DEFAULT), where + ": cannot open group");
  const hid_t g = group.get();

  Demo d;
  const auto steps = ReadNumber<int64_t>(g, "num_samples", H5T_NATIVE_INT64, where);
  if (!steps) Malformed("{}: attribute 'num_samples' is missing", where);
  if (*steps < 0 || *steps > INT_MAX) Malformed("{}: num_samples {} out of range", where, *steps);
  d.num_steps = static_cast<int>(*steps);
  d.instruction = ReadString(g, "instruction", where).value_or("");
  d.embodiment = ReadString(g, "embodiment", where).value_or("");
  d.camera = ReadString(g, "camera", where).value_or("agentview");
  d.embodiment_id = ReadNumber<uint32_t>(g, "embodiment_id", H5T_NATIVE_UINT32, where).value_or(0);
  d.control_rate_hz = ReadNumber<float>(g, "control_rate_hz", H5T_NATIVE_FLOAT, where).value_or(0);
  d.success = ReadNumber<uint8_t>(g, "success", H5T_NATIVE_UINT8, where).value_or(0) != 0;
  d.attributes = ReadStringAttrs(g, kDemoReserved, where);

  const auto actions =
      ReadArray(g, "actions", 2, *steps, H5T_NATIVE_FLOAT, true, where, &d.actions);
  d.action_dim = static_cast<int>(actions[1]);
  if (!Exists(g, "obs", where)) return d;  // foreign action-only files may have no obs at all
  const Handle obs = Own(H5Gopen2(g, "obs", H5P_DEFAULT), where + ": cannot open group 'obs'");
  const std::string at = where + "/obs";
  const auto proprio =
      ReadArray(obs.get(), "proprio", 2, *steps, H5T_NATIVE_FLOAT, false, at, &d.proprio);
  if (!proprio.empty()) d.proprio_dim = static_cast<int>(proprio[1]);
  const std::string rgb = d.camera + "_rgb";
  const auto frames = ReadArray(obs.get(), rgb, 4, *steps, H5T_NATIVE_UINT8, false, at, &d.frames);
  if (!frames.empty()) {
    if (frames[3] != 3) Malformed("{}/{}: has {} channels, 3 expected", at, rgb, frames[3]);
    d.height = static_cast<int>(frames[1]);
    d.width = static_cast<int>(frames[2]);
  }
  return d;
}

}  // namespace anyact::learning

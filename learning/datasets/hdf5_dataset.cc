// The robomimic/LIBERO layout on hdf5_io's checked calls: every failure names the file and object.

#include "learning/datasets/hdf5_dataset.h"

#include <algorithm>
#include <climits>
#include <set>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "core/error.h"
#include "core/log.h"
#include "learning/datasets/env_args.h"
#include "learning/datasets/feature_io.h"
#include "learning/datasets/hdf5_io.h"
#include "learning/datasets/latent_labels.h"

namespace anyact::learning {
using namespace hdf5;  // NOLINT: this file is the layout on top of those checked calls
namespace {

// Attributes the layout itself uses; user attributes may not shadow them.
const std::set<std::string> kDemoReserved = {"num_samples",   "instruction",     "embodiment",
                                             "embodiment_id", "control_rate_hz", "success",
                                             "camera",        "env_args"};
const std::set<std::string> kFileReserved = {"total", "env_args"};

// The rank of a numeric dataset; -1 for anything else (a group, a string dataset).
int DatasetRank(hid_t loc, const std::string& name, const std::string& where) {
  H5O_info_t info;
  if (H5Oget_info_by_name2(loc, name.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0)
    Fail("{}/{}: cannot inspect", where, name);
  if (info.type != H5O_TYPE_DATASET) return -1;
  const Handle set =
      Own(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), where + "/" + name + ": cannot open");
  const Handle type(H5Dget_type(set.get()));
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_INTEGER && cls != H5T_FLOAT) return -1;
  const Handle space(H5Dget_space(set.get()));
  return H5Sget_simple_extent_ndims(space.get());
}

// obs/ names the layout gives other meanings; a low-dimensional key may not take them.
bool IsLowDimKey(const std::string& name) {
  return name != "proprio" && name != "features" && !name.ends_with("_rgb") &&
         !name.ends_with("_depth");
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
  if (!d.depth.empty())
    CheckCount(where, "depth", d.depth.size(), "values",
               {{"num_steps", d.num_steps}, {"", d.height}, {"", d.width}});
  for (const auto& [name, frames] : d.views) {
    Require(!name.empty() && name.find('/') == std::string::npos && name != d.camera,
            "{}: view '{}' must be non-empty, contain no '/' and not be the camera '{}'", where,
            name, d.camera);
    CheckCount(where, "view '" + name + "'", frames.size(), "bytes",
               {{"num_steps", d.num_steps}, {"", d.height}, {"", d.width}, {"", 3}});
  }
  CheckCount(where, "proprio", d.proprio.size(), "values",
             {{"num_steps", d.num_steps}, {"proprio_dim", d.proprio_dim}});
  CheckCount(where, "actions", d.actions.size(), "values",
             {{"num_steps", d.num_steps}, {"action_dim", d.action_dim}});
  CheckText(where, "instruction", d.instruction);
  CheckText(where, "embodiment", d.embodiment);
  CheckText(where, "camera", d.camera);
  CheckAttributes(where, d.attributes, kDemoReserved);
  for (const auto& [key, series] : d.low_dim) {
    Require(!key.empty() && key.find('/') == std::string::npos && IsLowDimKey(key),
            "{}: low_dim key '{}' must be non-empty, contain no '/' and not be proprio, features "
            "or end in _rgb or _depth",
            where, key);
    Require(series.dim > 0, "{}: low_dim '{}' has dim {}, must be > 0", where, key, series.dim);
    CheckCount(where, "low_dim '" + key + "'", series.values.size(), "values",
               {{"num_steps", d.num_steps}, {"dim", series.dim}});
  }
  if (d.latent.num_tokens > 0) ValidateLatent(d.latent, d.num_steps, where);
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
  WriteString(group, "env_args", EnvArgsJson(d, true), where);
  for (const auto& [key, value] : d.attributes) WriteString(group, key, value, where);

  const auto t = static_cast<hsize_t>(d.num_steps);
  WriteArray(group, "actions", {t, static_cast<hsize_t>(d.action_dim)}, H5T_IEEE_F32LE,
             H5T_NATIVE_FLOAT, d.actions.data(), false, where);
  // Sparse, as robomimic and LIBERO store them: the episode ends (and succeeds) at its last step.
  std::vector<uint8_t> dones(t, 0), rewards(t, 0);
  if (t > 0) dones.back() = 1, rewards.back() = d.success ? 1 : 0;
  WriteArray(group, "dones", {t}, H5T_STD_U8LE, H5T_NATIVE_UINT8, dones.data(), false, where);
  WriteArray(group, "rewards", {t}, H5T_STD_U8LE, H5T_NATIVE_UINT8, rewards.data(), false, where);
  const Handle obs = Own(H5Gcreate2(group, "obs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         where + ": cannot create group 'obs'");
  if (d.proprio_dim > 0) {
    WriteArray(obs.get(), "proprio", {t, static_cast<hsize_t>(d.proprio_dim)}, H5T_IEEE_F32LE,
               H5T_NATIVE_FLOAT, d.proprio.data(), false, where + "/obs");
  }
  for (const auto& [key, series] : d.low_dim) {
    WriteArray(obs.get(), key, {t, static_cast<hsize_t>(series.dim)}, H5T_IEEE_F32LE,
               H5T_NATIVE_FLOAT, series.values.data(), false, where + "/obs");
  }
  if (d.height > 0 && d.width > 0) {
    WriteArray(obs.get(), d.camera + "_rgb",
               {t, static_cast<hsize_t>(d.height), static_cast<hsize_t>(d.width), 3}, H5T_STD_U8LE,
               H5T_NATIVE_UINT8, d.frames.data(), true, where + "/obs");
  }
  for (const auto& [name, frames] : d.views) {
    WriteArray(obs.get(), name + "_rgb",
               {t, static_cast<hsize_t>(d.height), static_cast<hsize_t>(d.width), 3}, H5T_STD_U8LE,
               H5T_NATIVE_UINT8, frames.data(), true, where + "/obs");
  }
  if (!d.depth.empty()) {
    const Handle half = HalfType();
    WriteArray(obs.get(), d.camera + "_depth",
               {t, static_cast<hsize_t>(d.height), static_cast<hsize_t>(d.width), 1}, half.get(),
               H5T_NATIVE_FLOAT, d.depth.data(), true, where + "/obs");
  }
  if (d.latent.num_tokens > 0) hdf5::WriteLatent(group, d.latent, where);
}

// The index-th demo's group of a file open for writing, its path for messages and its steps.
Handle OpenDemoForUpdate(const std::string& path, hid_t data, const std::vector<std::string>& names,
                         int index, std::string* where, int64_t* steps) {
  if (index < 0 || index >= static_cast<int>(names.size())) {
    throw std::out_of_range(fmt::format("{}: demo index {} out of range, the file has {} demos",
                                        path, index, names.size()));
  }
  const std::string& name = names[static_cast<size_t>(index)];
  *where = path + ": data/" + name;
  Handle group = Own(H5Gopen2(data, name.c_str(), H5P_DEFAULT), *where + ": cannot open group");
  const auto n = ReadNumber<int64_t>(group.get(), "num_samples", H5T_NATIVE_INT64, *where);
  if (!n) Malformed("{}: attribute 'num_samples' is missing", *where);
  *steps = *n;
  return group;
}

}  // namespace

struct DatasetWriter::State {
  std::string path;
  Handle file;
  Handle data;
  int size = 0;
  std::vector<std::string> names;  // demo groups in numeric order
  uint64_t next_index = 0;         // after the highest demo_<n>, so gaps never cause a clash
  int64_t total = 0;
  bool env_args = false;  // the file-level env_args is written (from the first demo)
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
    s->names.push_back(name);
    s->next_index = number + 1;
  }
  s->env_args = OpenAttr(s->data.get(), "env_args", path + ": data").ok();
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
  s.names.push_back(name);
  s.next_index += 1;
  s.total += demo.num_steps;
  if (!s.env_args)
    WriteString(s.data.get(), "env_args", EnvArgsJson(demo, false), s.path + ": data");
  s.env_args = true;
  WriteAttr(s.data.get(), "total", H5T_STD_I64LE, H5T_NATIVE_INT64, &s.total, s.path + ": data");
  if (H5Fflush(s.file.get(), H5F_SCOPE_LOCAL) < 0) Fail("{}: cannot flush", s.path);
}

void DatasetWriter::WriteLatent(int index, const LatentLabels& labels) {
  if (!state_) throw std::logic_error("DatasetWriter::WriteLatent on a closed writer");
  std::string where;
  int64_t steps = 0;
  const Handle group =
      OpenDemoForUpdate(state_->path, state_->data.get(), state_->names, index, &where, &steps);
  ValidateLatent(labels, steps, where);
  hdf5::WriteLatent(group.get(), labels, where);
  if (H5Fflush(state_->file.get(), H5F_SCOPE_LOCAL) < 0) Fail("{}: cannot flush", state_->path);
}

void DatasetWriter::WriteFeatures(int index, const PatchFeatures& features) {
  if (!state_) throw std::logic_error("DatasetWriter::WriteFeatures on a closed writer");
  std::string where;
  int64_t steps = 0;
  const Handle group =
      OpenDemoForUpdate(state_->path, state_->data.get(), state_->names, index, &where, &steps);
  hdf5::ValidateFeatures(features, steps, where);
  const Handle obs =
      Exists(group.get(), "obs", where)
          ? Own(H5Gopen2(group.get(), "obs", H5P_DEFAULT), where + "/obs: cannot open")
          : Own(H5Gcreate2(group.get(), "obs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                where + "/obs: cannot create");
  hdf5::WriteFeatures(obs.get(), features, where);
  if (H5Fflush(state_->file.get(), H5F_SCOPE_LOCAL) < 0) Fail("{}: cannot flush", state_->path);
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

Demo DatasetReader::Read(int index) const { return Read(index, ReadParts{}); }

Demo DatasetReader::Read(int index, const ReadParts& parts) const {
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

  if (parts.actions) {
    const auto actions =
        ReadArray(g, "actions", 2, *steps, H5T_NATIVE_FLOAT, true, where, &d.actions);
    d.action_dim = static_cast<int>(actions[1]);
  }
  d.latent = ReadLatent(g, *steps, where);
  if (!Exists(g, "obs", where)) return d;  // foreign action-only files may have no obs at all
  const Handle obs = Own(H5Gopen2(g, "obs", H5P_DEFAULT), where + ": cannot open group 'obs'");
  const std::string at = where + "/obs";
  const auto proprio =
      ReadArray(obs.get(), "proprio", 2, *steps, H5T_NATIVE_FLOAT, false, at, &d.proprio);
  if (!proprio.empty()) d.proprio_dim = static_cast<int>(proprio[1]);
  // obs/'s names, listed once for the state series and the other cameras' views.
  const std::vector<std::string> names = parts.low_dim || (parts.views && parts.frames)
                                             ? ListNames(obs.get(), at)
                                             : std::vector<std::string>{};
  for (const std::string& key : parts.low_dim ? names : std::vector<std::string>{}) {
    // A foreign file's other obs (object states, depth images) are not low-dimensional series.
    if (!IsLowDimKey(key) || DatasetRank(obs.get(), key, at) != 2) continue;
    LowDimSeries series;
    const auto dims =
        ReadArray(obs.get(), key, 2, *steps, H5T_NATIVE_FLOAT, true, at, &series.values);
    series.dim = static_cast<int>(dims[1]);
    d.low_dim[key] = std::move(series);
  }
  if (parts.features) d.features = hdf5::ReadFeatures(obs.get(), *steps, where);
  if (!parts.frames) return d;
  const std::string rgb = d.camera + "_rgb";
  const auto frames = ReadArray(obs.get(), rgb, 4, *steps, H5T_NATIVE_UINT8, false, at, &d.frames);
  if (!frames.empty()) {
    if (frames[3] != 3) Malformed("{}/{}: has {} channels, 3 expected", at, rgb, frames[3]);
    d.height = static_cast<int>(frames[1]);
    d.width = static_cast<int>(frames[2]);
  }
  const std::string depth = d.camera + "_depth";
  const auto depth_dims =
      ReadArray(obs.get(), depth, 4, *steps, H5T_NATIVE_FLOAT, false, at, &d.depth);
  if (!depth_dims.empty() && (depth_dims[1] != hsize_t(d.height) ||
                              depth_dims[2] != hsize_t(d.width) || depth_dims[3] != 1))
    Malformed("{}/{}: {} x {} x {}, the frames are {} x {} x 1", at, depth, depth_dims[1],
              depth_dims[2], depth_dims[3], d.height, d.width);
  const bool views = parts.views && d.height > 0;
  for (const std::string& key : views ? names : std::vector<std::string>{}) {
    if (!key.ends_with("_rgb") || key == rgb || DatasetRank(obs.get(), key, at) != 4) continue;
    std::vector<uint8_t> view;
    const auto dims = ReadArray(obs.get(), key, 4, *steps, H5T_NATIVE_UINT8, true, at, &view);
    // A foreign file's view of another size is not one of this demo's views; it is skipped.
    if (dims[1] != hsize_t(d.height) || dims[2] != hsize_t(d.width) || dims[3] != 3) continue;
    d.views[key.substr(0, key.size() - 4)] = std::move(view);
  }
  return d;
}

}  // namespace anyact::learning

#include "learning/datasets/patch_features.h"

#include <fmt/format.h>

#include <fstream>

#include "learning/datasets/feature_io.h"
#include "learning/datasets/hdf5_io.h"

namespace anyact::learning {

std::string BackboneId(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::RuntimeError(path + ": cannot read the backbone to compute its id");
  uint64_t h = 1469598103934665603ull;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i)
      h = (h ^ static_cast<uint8_t>(buf[i])) * 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

namespace hdf5 {
namespace {

constexpr char kName[] = "features";

}  // namespace

void ValidateFeatures(const PatchFeatures& f, int64_t num_steps, const std::string& where) {
  const std::string at = where + "/obs/features";
  Require(f.num_patches > 0 && f.dim > 0, "{}: {} patches x {} features, both must be > 0", at,
          f.num_patches, f.dim);
  const auto expected = static_cast<size_t>(num_steps) * f.num_patches * f.dim;
  Require(f.half.size() == expected, "{}: {} values, {} steps x {} x {} = {} expected", at,
          f.half.size(), num_steps, f.num_patches, f.dim, expected);
  Require(!f.backbone.empty(), "{}: the backbone id is empty", at);
}

void WriteFeatures(hid_t obs, const PatchFeatures& f, const std::string& where) {
  const std::string at = where + "/obs/features";
  if (Exists(obs, kName, where) && H5Ldelete(obs, kName, H5P_DEFAULT) < 0)
    Fail("{}: cannot replace the old features", at);
  const Handle type = HalfType();
  const std::vector<hsize_t> dims = {f.half.size() / (size_t(f.num_patches) * f.dim),
                                     hsize_t(f.num_patches), hsize_t(f.dim)};
  WriteArray(obs, kName, dims, type.get(), type.get(), f.half.data(), false, where + "/obs");
  const Handle set = Own(H5Dopen2(obs, kName, H5P_DEFAULT), at + ": cannot open dataset");
  WriteString(set.get(), "backbone", f.backbone, at);
}

PatchFeatures ReadFeatures(hid_t obs, int64_t num_steps, const std::string& where) {
  PatchFeatures f;
  if (!Exists(obs, kName, where + "/obs")) return f;
  const std::string at = where + "/obs/features";
  const Handle set = Own(H5Dopen2(obs, kName, H5P_DEFAULT), at + ": cannot open dataset");
  const Handle type(H5Dget_type(set.get()));
  if (H5Tget_class(type.get()) != H5T_FLOAT || H5Tget_size(type.get()) != 2)
    Malformed("{}: is not float16", at);
  f.backbone = ReadString(set.get(), "backbone", at).value_or("");
  if (f.backbone.empty()) Malformed("{}: attribute 'backbone' is missing", at);
  const Handle half = HalfType();
  const auto dims = ReadArray(obs, kName, 3, num_steps, half.get(), true, where + "/obs", &f.half);
  f.num_patches = static_cast<int>(dims[1]);
  f.dim = static_cast<int>(dims[2]);
  return f;
}

}  // namespace hdf5
}  // namespace anyact::learning

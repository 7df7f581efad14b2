#include "learning/datasets/latent_labels.h"

#include <algorithm>

#include "learning/datasets/hdf5_io.h"

namespace anyact::learning::hdf5 {

void ValidateLatent(const LatentLabels& l, int64_t num_steps, const std::string& where) {
  const std::string at = where + "/latent";
  Require(l.num_tokens > 0, "{}: num_tokens is {}, must be > 0", at, l.num_tokens);
  Require(l.num_codes > 0, "{}: num_codes is {}, must be > 0", at, l.num_codes);
  Require(l.k > 0, "{}: k is {}, must be > 0", at, l.k);
  const auto expected = static_cast<size_t>(num_steps) * static_cast<size_t>(l.num_tokens);
  Require(l.tokens.size() == expected, "{}: tokens has {} values, {} steps x {} = {} expected", at,
          l.tokens.size(), num_steps, l.num_tokens, expected);
  Require(l.history.size() == expected, "{}: history has {} values, {} steps x {} = {} expected",
          at, l.history.size(), num_steps, l.num_tokens, expected);
  const auto in_range = [&](int32_t c) { return c >= 0 && c < l.num_codes; };
  Require(std::all_of(l.tokens.begin(), l.tokens.end(), in_range), "{}: a token is outside [0, {})",
          at, l.num_codes);
  Require(std::all_of(l.history.begin(), l.history.end(),
                      [&](int32_t c) { return c == -1 || in_range(c); }),
          "{}: a history token is outside [0, {}) and not -1", at, l.num_codes);
  Require(l.model.find('\0') == std::string::npos, "{}: model contains a NUL byte", at);
}

void WriteLatent(hid_t demo_group, const LatentLabels& l, const std::string& where) {
  const std::string at = where + "/latent";
  if (Exists(demo_group, "latent", where) && H5Ldelete(demo_group, "latent", H5P_DEFAULT) < 0) {
    Fail("{}: cannot replace the old labels", at);
  }
  const Handle group = Own(H5Gcreate2(demo_group, "latent", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                           at + ": cannot create group");
  const int32_t codes = l.num_codes, k = l.k;
  WriteAttr(group.get(), "num_codes", H5T_STD_I32LE, H5T_NATIVE_INT32, &codes, at);
  WriteAttr(group.get(), "k", H5T_STD_I32LE, H5T_NATIVE_INT32, &k, at);
  WriteString(group.get(), "model", l.model, at);
  const std::vector<hsize_t> dims = {l.tokens.size() / static_cast<size_t>(l.num_tokens),
                                     static_cast<hsize_t>(l.num_tokens)};
  WriteArray(group.get(), "tokens", dims, H5T_STD_I32LE, H5T_NATIVE_INT32, l.tokens.data(), false,
             at);
  WriteArray(group.get(), "history", dims, H5T_STD_I32LE, H5T_NATIVE_INT32, l.history.data(), false,
             at);
}

LatentLabels ReadLatent(hid_t demo_group, int64_t num_steps, const std::string& where) {
  LatentLabels l;
  if (!Exists(demo_group, "latent", where)) return l;
  const std::string at = where + "/latent";
  const Handle group = Own(H5Gopen2(demo_group, "latent", H5P_DEFAULT), at + ": cannot open group");
  const auto tokens =
      ReadArray(group.get(), "tokens", 2, num_steps, H5T_NATIVE_INT32, true, at, &l.tokens);
  const auto history =
      ReadArray(group.get(), "history", 2, num_steps, H5T_NATIVE_INT32, true, at, &l.history);
  if (tokens != history) Malformed("{}: tokens and history differ in shape", at);
  l.num_tokens = static_cast<int>(tokens[1]);
  const auto codes = ReadNumber<int32_t>(group.get(), "num_codes", H5T_NATIVE_INT32, at);
  const auto k = ReadNumber<int32_t>(group.get(), "k", H5T_NATIVE_INT32, at);
  if (!codes || !k) Malformed("{}: attribute 'num_codes' or 'k' is missing", at);
  l.num_codes = *codes, l.k = *k;
  l.model = ReadString(group.get(), "model", at).value_or("");
  try {
    ValidateLatent(l, num_steps, where);
  } catch (const std::invalid_argument& e) {
    Malformed("{}", e.what());
  }
  return l;
}

}  // namespace anyact::learning::hdf5

#pragma once
// Demonstration datasets in HDF5 with the robomimic/LIBERO layout, shared by every simulator:
//   data                  attrs: total (steps over all demos), env_args (robomimic's JSON, from
//                                the first demo) and the file-level attributes
//   data/demo_<n>         attrs: num_samples, instruction, embodiment, embodiment_id,
//                                control_rate_hz, success, camera, env_args (with the task), and
//                                the demo's attributes
//   data/demo_<n>/actions            T x A float32
//   data/demo_<n>/dones, rewards     T uint8: 1 at the last step (rewards: when it succeeded)
//   data/demo_<n>/obs/proprio        T x P float32 (only when P > 0)
//   data/demo_<n>/obs/<key>          T x K float32 low-dimensional state (LIBERO's ee_pos, ...)
//   data/demo_<n>/obs/<camera>_rgb   T x H x W x 3 uint8, one gzip'd chunk per frame (H*W > 0)
//   data/demo_<n>/obs/<camera>_depth T x H x W x 1 float16 metres, chunked as the frames (optional)
//   data/demo_<n>/obs/features       T x P x D float16 patch features (after `anyact features`)
//   data/demo_<n>/latent/tokens      T x N int32 latent action codes   (after `anyact label`)
//   data/demo_<n>/latent/history     T x N int32, -1 where there is no history
//                                    attrs: num_codes, k, model
// Strings are variable-length UTF-8 so h5py reads them back as str. Debian's HDF5 is the serial,
// non-thread-safe build: use all readers and writers from one thread at a time.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "learning/datasets/patch_features.h"

namespace anyact::learning {

// The latent actions of a demo from the latent action model (never from its actions): at step t,
// tokens are the codes of the frame pair (o_t, o_t+k) (k clamped at the last frame) and history
// those of (o_t-k, o_t), the previous latent action the policy is prompted with.
struct LatentLabels {
  int num_tokens = 0;                    // N per step; 0: the demo is not labelled
  int num_codes = 0;                     // codes are in [0, num_codes)
  int k = 0;                             // frames between the two of a pair
  std::string model;                     // the LAM that produced them (its folder)
  std::vector<int32_t> tokens, history;  // T x N, row-major
};

// A low-dimensional observation series beside proprio: T x dim, row-major.
struct LowDimSeries {
  int dim = 0;
  std::vector<float> values;
  bool operator==(const LowDimSeries&) const = default;
};

// One demonstration: T steps of frames, proprioception and actions, with its metadata.
struct Demo {
  std::string instruction;
  std::string embodiment;  // e.g. "planar_nav"
  uint32_t embodiment_id = 0;
  float control_rate_hz = 0;
  bool success = false;
  std::string camera = "agentview";  // frames go to obs/<camera>_rgb
  int num_steps = 0;                 // T
  int height = 0, width = 0;         // frame size; frames may be empty (0x0) for action-only data
  std::vector<uint8_t> frames;       // T x H x W x 3, row-major
  std::vector<float> depth;          // T x H x W metres along the optical axis; empty: none
  // Other cameras' frames at the same size (an arm's wrist view), T x H x W x 3 each, written as
  // obs/<name>_rgb; a name may not be the camera's own or contain '/'.
  std::map<std::string, std::vector<uint8_t>> views;
  int proprio_dim = 0;
  std::vector<float> proprio;  // T x proprio_dim
  int action_dim = 0;
  std::vector<float> actions;                     // T x action_dim
  std::map<std::string, std::string> attributes;  // extra metadata (episode id, house, ...)
  // Named state series under obs/ (arms: ee_pos, ee_ori as a quaternion, gripper_states,
  // joint_states, as LIBERO stores them); a key may not be proprio or features, nor end in _rgb
  // or _depth.
  std::map<std::string, LowDimSeries> low_dim;
  LatentLabels latent;     // written when latent.num_tokens > 0
  PatchFeatures features;  // read with ReadParts::features; written by WriteFeatures only
};

class DatasetWriter {
 public:
  // Creates (truncating) a file; file-level attributes (env name, generator, seed, ...).
  // Throws std::invalid_argument for a reserved or empty key, core::RuntimeError naming the path.
  static DatasetWriter Create(const std::string& path,
                              const std::map<std::string, std::string>& attributes = {});
  // Opens an existing file to append more demos (resumable generation); keeps what is there.
  // New demos are numbered after the highest existing demo_<n>.
  static DatasetWriter Append(const std::string& path);

  DatasetWriter(DatasetWriter&& other) noexcept;
  DatasetWriter& operator=(DatasetWriter&& other) noexcept;
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;
  ~DatasetWriter();  // closes; a failure there is logged, call Close() to see it thrown

  // Validates (sizes consistent with num_steps and dims; throws std::invalid_argument naming the
  // field) and writes data/demo_<n>, then flushes so a crash later keeps the demos written so far.
  void Write(const Demo& demo);
  // Replaces the latent labels of the index-th demo (numeric order, as DatasetReader::Read);
  // throws std::invalid_argument for labels that do not fit the demo's steps or code range.
  void WriteLatent(int index, const LatentLabels& labels);
  // Replaces the feature cache of the index-th demo; throws std::invalid_argument when it does
  // not hold T x P x D values.
  void WriteFeatures(int index, const PatchFeatures& features);
  int size() const;  // demos in the file
  void Close();      // also done by the destructor; flushes. Write after Close throws logic_error.

 private:
  struct State;
  explicit DatasetWriter(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

class DatasetReader {
 public:
  // Throws core::RuntimeError naming the path: missing file, not HDF5, truncated, no "data" group.
  static DatasetReader Open(const std::string& path);

  DatasetReader(DatasetReader&& other) noexcept;
  DatasetReader& operator=(DatasetReader&& other) noexcept;
  DatasetReader(const DatasetReader&) = delete;
  DatasetReader& operator=(const DatasetReader&) = delete;
  ~DatasetReader();

  int size() const;
  // Demos in numeric order (demo_2 before demo_10). Throws std::out_of_range for a bad index and
  // core::RuntimeError naming the demo and the dataset/attribute that is missing or malformed.
  Demo Read(int index) const;
  // Training reads features instead of frames: decoding frames is most of a read's cost.
  struct ReadParts {
    bool frames = true;
    bool features = false;  // Demo::features stays empty (P = 0) when the demo has none
    bool actions = true;    // false: Demo::actions stays empty (labelling never reads them)
    bool low_dim = true;    // false: Demo::low_dim stays empty (training never reads it)
    bool views = true;      // with frames; false: Demo::views stays empty (nor does training)
  };
  Demo Read(int index, const ReadParts& parts) const;
  std::map<std::string, std::string> attributes() const;  // file-level

 private:
  struct State;
  explicit DatasetReader(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace anyact::learning

// HDF5 demonstration datasets: field-exact round trips, appending, validation, damaged files and
// the numeric demo order.

#include "learning/datasets/hdf5_dataset.h"

#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/support/message_of.h"

namespace anyact::learning {
namespace {

std::string TempPath(const std::string& name) {
  const std::string path = ::testing::TempDir() + "anyact_dataset_" + name;
  std::filesystem::remove(path);
  return path;
}

// A demo whose every value depends on seed, so a swapped or shifted array cannot pass.
Demo MakeDemo(int seed, int steps, int height, int width, int proprio_dim, int action_dim) {
  Demo demo;
  demo.instruction = "walk to the kitchen, then stop #" + std::to_string(seed) + " — ünïcode";
  demo.embodiment = "planar_nav";
  demo.embodiment_id = 7 + seed;
  demo.control_rate_hz = 10.5f + seed;
  demo.success = seed % 2 == 0;
  demo.camera = seed == 1 ? "wrist" : "agentview";
  demo.num_steps = steps;
  demo.height = height;
  demo.width = width;
  demo.frames.resize(static_cast<size_t>(steps) * height * width * 3);
  for (size_t i = 0; i < demo.frames.size(); ++i) demo.frames[i] = (i * 31 + seed) % 256;
  demo.proprio_dim = proprio_dim;
  for (int i = 0; i < steps * proprio_dim; ++i) demo.proprio.push_back(0.25f * i - seed);
  demo.action_dim = action_dim;
  for (int i = 0; i < steps * action_dim; ++i) demo.actions.push_back(-1.5f * i + 0.125f * seed);
  demo.attributes = {{"episode_id", "ep" + std::to_string(seed)},
                     {"house", "h" + std::to_string(seed * 3)}};
  // Depth (exact in float16: multiples of 1/8 below 64 m) beside the frames of the first demo.
  if (seed == 0 && height > 0) {
    for (int i = 0; i < steps * height * width; ++i) demo.depth.push_back(0.125f * (i % 400));
    // A second camera's frames (an arm's wrist view) beside the first.
    std::vector<uint8_t>& wrist = demo.views["wristview"];
    for (size_t i = 0; i < demo.frames.size(); ++i) wrist.push_back((i * 7 + 3) % 256);
  }
  if (proprio_dim > 0) {
    // LIBERO's low-dimensional keys, two of them: their own widths and values.
    for (int i = 0; i < steps * 4; ++i) demo.low_dim["ee_ori"].values.push_back(0.5f * i + seed);
    demo.low_dim["ee_ori"].dim = 4;
    for (int i = 0; i < steps * 7; ++i) demo.low_dim["joint_states"].values.push_back(-0.1f * i);
    demo.low_dim["joint_states"].dim = 7;
  }
  return demo;
}

void ExpectSameDemo(const Demo& expected, const Demo& actual) {
  EXPECT_EQ(actual.instruction, expected.instruction);
  EXPECT_EQ(actual.embodiment, expected.embodiment);
  EXPECT_EQ(actual.embodiment_id, expected.embodiment_id);
  EXPECT_EQ(actual.control_rate_hz, expected.control_rate_hz);
  EXPECT_EQ(actual.success, expected.success);
  EXPECT_EQ(actual.camera, expected.camera);
  EXPECT_EQ(actual.num_steps, expected.num_steps);
  EXPECT_EQ(actual.height, expected.height);
  EXPECT_EQ(actual.width, expected.width);
  EXPECT_EQ(actual.frames, expected.frames);
  EXPECT_EQ(actual.depth, expected.depth);
  EXPECT_EQ(actual.proprio_dim, expected.proprio_dim);
  EXPECT_EQ(actual.proprio, expected.proprio);
  EXPECT_EQ(actual.action_dim, expected.action_dim);
  EXPECT_EQ(actual.actions, expected.actions);
  EXPECT_EQ(actual.attributes, expected.attributes);
  EXPECT_EQ(actual.low_dim, expected.low_dim);
  EXPECT_EQ(actual.views, expected.views);
}

// The three shapes of demo the simulators produce: with frames, action-only, with proprio.
std::vector<Demo> ThreeDemos() {
  return {MakeDemo(0, 3, 16, 12, 0, 2), MakeDemo(1, 5, 0, 0, 0, 4), MakeDemo(2, 4, 0, 0, 6, 3)};
}

std::string WriteThree(const std::string& name) {
  const std::string path = TempPath(name);
  DatasetWriter writer = DatasetWriter::Create(path, {{"env", "PlanarNav-v0"}, {"seed", "42"}});
  for (const Demo& demo : ThreeDemos()) writer.Write(demo);
  EXPECT_EQ(writer.size(), 3);
  writer.Close();
  return path;
}

using anyact::testing::MessageOf;

// A 1-D uint8 dataset, read with the C API.
std::vector<uint8_t> ReadBytes(hid_t file, const std::string& name) {
  const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (set < 0) return {};
  const hid_t space = H5Dget_space(set);
  std::vector<uint8_t> out(static_cast<size_t>(H5Sget_simple_extent_npoints(space)));
  if (H5Dread(set, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) out.clear();
  H5Sclose(space);
  H5Dclose(set);
  return out;
}

// A variable-length string attribute of an object, read with the C API.
std::string ReadText(hid_t file, const std::string& object, const std::string& name) {
  const hid_t attr = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (attr < 0) return "";
  const hid_t type = H5Aget_type(attr);
  char* text = nullptr;
  std::string out;
  if (H5Aread(attr, type, &text) >= 0 && text != nullptr) out = text;
  H5free_memory(text);
  H5Tclose(type);
  H5Aclose(attr);
  return out;
}

TEST(Hdf5DatasetTest, RoundTripsThreeDemosFieldExact) {
  const std::string path = WriteThree("roundtrip.hdf5");
  const DatasetReader reader = DatasetReader::Open(path);
  ASSERT_EQ(reader.size(), 3);
  const std::map<std::string, std::string> file_attrs = {{"env", "PlanarNav-v0"}, {"seed", "42"}};
  EXPECT_EQ(reader.attributes(), file_attrs);
  const std::vector<Demo> expected = ThreeDemos();
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("demo " + std::to_string(i));
    ExpectSameDemo(expected[i], reader.Read(i));
  }
  // Training reads skip the state series; demo 2 has two.
  EXPECT_EQ(reader.Read(2).low_dim.size(), 2u);
  EXPECT_TRUE(reader.Read(2, {.low_dim = false}).low_dim.empty());
  // And the other cameras' frames; demo 0 has one.
  EXPECT_EQ(reader.Read(0).views.size(), 1u);
  EXPECT_TRUE(reader.Read(0, {.views = false}).views.empty());
  EXPECT_TRUE(reader.Read(0, {.frames = false}).views.empty());
}

TEST(Hdf5DatasetTest, WritesTheRobomimicLayout) {
  const std::string path = WriteThree("layout.hdf5");
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  int64_t total = 0;
  const hid_t attr = H5Aopen_by_name(file, "data", "total", H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(attr, 0);
  ASSERT_GE(H5Aread(attr, H5T_NATIVE_INT64, &total), 0);
  H5Aclose(attr);
  EXPECT_EQ(total, 3 + 5 + 4);
  EXPECT_GT(H5Lexists(file, "data/demo_0/obs/agentview_rgb", H5P_DEFAULT), 0);
  EXPECT_GT(H5Lexists(file, "data/demo_0/obs/agentview_depth", H5P_DEFAULT), 0);
  EXPECT_EQ(H5Lexists(file, "data/demo_2/obs/agentview_depth", H5P_DEFAULT), 0);
  EXPECT_GT(H5Lexists(file, "data/demo_0/obs/wristview_rgb", H5P_DEFAULT), 0);
  {
    const hid_t depth = H5Dopen2(file, "data/demo_0/obs/agentview_depth", H5P_DEFAULT);
    const hid_t type = H5Dget_type(depth);
    EXPECT_EQ(H5Tget_class(type), H5T_FLOAT);
    EXPECT_EQ(H5Tget_size(type), 2u);  // float16, as h5py reads it
    H5Tclose(type);
    H5Dclose(depth);
  }
  EXPECT_EQ(H5Lexists(file, "data/demo_0/obs/proprio", H5P_DEFAULT), 0);    // P = 0
  EXPECT_EQ(H5Lexists(file, "data/demo_1/obs/wrist_rgb", H5P_DEFAULT), 0);  // no frames
  EXPECT_GT(H5Lexists(file, "data/demo_2/obs/proprio", H5P_DEFAULT), 0);
  EXPECT_GT(H5Lexists(file, "data/demo_2/obs/ee_ori", H5P_DEFAULT), 0);
  EXPECT_GT(H5Lexists(file, "data/demo_2/obs/joint_states", H5P_DEFAULT), 0);
  // dones and rewards: 1 at the last step; rewards only for a success (demo 0 succeeded, 1 not).
  for (const auto& [demo, rewarded] : {std::pair{"demo_0", true}, std::pair{"demo_1", false}}) {
    SCOPED_TRACE(demo);
    const std::vector<uint8_t> dones = ReadBytes(file, std::string("data/") + demo + "/dones");
    const std::vector<uint8_t> rewards = ReadBytes(file, std::string("data/") + demo + "/rewards");
    std::vector<uint8_t> last(dones.size(), 0);
    ASSERT_FALSE(last.empty());
    last.back() = 1;
    EXPECT_EQ(dones, last);
    if (!rewarded) last.back() = 0;
    EXPECT_EQ(rewards, last);
  }
  // robomimic's env_args, a JSON string on the file and on each demo (with its task there).
  EXPECT_EQ(ReadText(file, "data", "env_args"),
            R"({"env_name":"anyact_planar_nav","type":"anyact","env_kwargs":{"embodiment":)"
            R"("planar_nav","embodiment_id":7,"camera":"agentview","camera_height":16,)"
            R"("camera_width":12,"control_rate_hz":10.5}})");
  EXPECT_NE(ReadText(file, "data/demo_2", "env_args").find(R"("embodiment_id":9)"),
            std::string::npos);
  // Frames are chunked one per step and gzip-compressed.
  const hid_t set = H5Dopen2(file, "data/demo_0/obs/agentview_rgb", H5P_DEFAULT);
  ASSERT_GE(set, 0);
  const hid_t dcpl = H5Dget_create_plist(set);
  hsize_t chunk[4] = {};
  ASSERT_EQ(H5Pget_chunk(dcpl, 4, chunk), 4);
  EXPECT_EQ(chunk[0], 1u);
  EXPECT_EQ(chunk[1], 16u);
  EXPECT_EQ(chunk[2], 12u);
  EXPECT_EQ(chunk[3], 3u);
  unsigned flags = 0, level = 0;
  size_t nelem = 1;
  ASSERT_GE(
      H5Pget_filter_by_id2(dcpl, H5Z_FILTER_DEFLATE, &flags, &nelem, &level, 0, nullptr, nullptr),
      0);
  EXPECT_EQ(level, 4u);
  H5Pclose(dcpl);
  H5Dclose(set);
  H5Fclose(file);
}

TEST(Hdf5DatasetTest, AppendAddsDemo3AndKeepsTheRest) {
  const std::string path = WriteThree("append.hdf5");
  const Demo fourth = MakeDemo(3, 2, 8, 6, 5, 1);
  {
    DatasetWriter writer = DatasetWriter::Append(path);
    EXPECT_EQ(writer.size(), 3);
    writer.Write(fourth);
    EXPECT_EQ(writer.size(), 4);
  }  // the destructor closes
  const DatasetReader reader = DatasetReader::Open(path);
  ASSERT_EQ(reader.size(), 4);
  EXPECT_EQ(reader.attributes().at("env"), "PlanarNav-v0");
  const std::vector<Demo> expected = ThreeDemos();
  for (int i = 0; i < 3; ++i) ExpectSameDemo(expected[i], reader.Read(i));
  ExpectSameDemo(fourth, reader.Read(3));
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_GT(H5Lexists(file, "data/demo_3", H5P_DEFAULT), 0);
  H5Fclose(file);
}

TEST(Hdf5DatasetTest, WriteRejectsInconsistentSizesNamingTheField) {
  const std::string path = TempPath("invalid.hdf5");
  DatasetWriter writer = DatasetWriter::Create(path);
  Demo frames = MakeDemo(0, 2, 16, 12, 0, 2);
  frames.frames.resize(100);
  const std::string message = MessageOf([&] { writer.Write(frames); });
  EXPECT_NE(message.find("frames has 100 bytes, num_steps 2 x 16 x 12 x 3 = 1152 expected"),
            std::string::npos)
      << message;
  EXPECT_THROW(writer.Write(frames), std::invalid_argument);

  Demo proprio = MakeDemo(0, 2, 0, 0, 3, 2);
  proprio.proprio.pop_back();
  EXPECT_NE(MessageOf([&] {
              writer.Write(proprio);
            }).find("proprio has 5 values, num_steps 2 x proprio_dim 3 = 6 expected"),
            std::string::npos);
  Demo actions = MakeDemo(0, 2, 0, 0, 0, 2);
  actions.num_steps = 3;
  EXPECT_NE(MessageOf([&] {
              writer.Write(actions);
            }).find("actions has 4 values, num_steps 3 x action_dim 2 = 6 expected"),
            std::string::npos);
  Demo reserved = MakeDemo(0, 2, 0, 0, 0, 2);
  reserved.attributes["success"] = "yes";
  EXPECT_NE(MessageOf([&] { writer.Write(reserved); }).find("'success' is reserved"),
            std::string::npos);
  Demo short_series = MakeDemo(0, 2, 0, 0, 3, 2);
  short_series.low_dim["joint_states"].values.pop_back();
  EXPECT_NE(MessageOf([&] {
              writer.Write(short_series);
            }).find("low_dim 'joint_states' has 13 values, num_steps 2 x dim 7 = 14 expected"),
            std::string::npos);
  Demo frames_key = MakeDemo(0, 2, 0, 0, 3, 2);
  frames_key.low_dim["wrist_rgb"] = {.dim = 1, .values = {1, 2}};
  EXPECT_NE(MessageOf([&] { writer.Write(frames_key); }).find("low_dim key 'wrist_rgb'"),
            std::string::npos);
  Demo short_view = MakeDemo(0, 2, 16, 12, 0, 2);
  short_view.views["wristview"].pop_back();
  EXPECT_NE(MessageOf([&] {
              writer.Write(short_view);
            }).find("view 'wristview' has 1151 bytes, num_steps 2 x 16 x 12 x 3 = 1152 expected"),
            std::string::npos);
  Demo own_view = MakeDemo(0, 2, 16, 12, 0, 2);
  own_view.views["agentview"] = own_view.frames;
  EXPECT_NE(MessageOf([&] { writer.Write(own_view); }).find("not be the camera 'agentview'"),
            std::string::npos);
  EXPECT_EQ(writer.size(), 0);  // nothing half-written
  writer.Close();
  EXPECT_EQ(DatasetReader::Open(path).size(), 0);
}

TEST(Hdf5DatasetTest, OpenOfMissingFileNamesThePath) {
  const std::string path = TempPath("missing.hdf5");
  EXPECT_THROW(DatasetReader::Open(path), core::RuntimeError);
  EXPECT_NE(MessageOf([&] { DatasetReader::Open(path); }).find(path), std::string::npos);
  EXPECT_THROW(DatasetWriter::Append(path), core::RuntimeError);
}

TEST(Hdf5DatasetTest, OpenOfNonHdf5FileNamesThePath) {
  const std::string path = TempPath("text.hdf5");
  std::ofstream(path) << "episode,instruction\n0,walk to the kitchen\n";
  EXPECT_THROW(DatasetReader::Open(path), core::RuntimeError);
  const std::string message = MessageOf([&] { DatasetReader::Open(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("not an HDF5 file"), std::string::npos) << message;
}

TEST(Hdf5DatasetTest, OpenOfTruncatedFileNamesThePath) {
  const std::string path = WriteThree("truncated.hdf5");
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size / 2);
  EXPECT_THROW(DatasetReader::Open(path), core::RuntimeError);
  const std::string message = MessageOf([&] { DatasetReader::Open(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

TEST(Hdf5DatasetTest, OpenOfFileWithoutDataGroupNamesThePath) {
  const std::string path = TempPath("nodata.hdf5");
  H5Fclose(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  const std::string message = MessageOf([&] { DatasetReader::Open(path); });
  EXPECT_NE(message.find(path + ": no 'data' group"), std::string::npos) << message;
}

TEST(Hdf5DatasetTest, ReadOutOfRangeSaysSo) {
  const DatasetReader reader = DatasetReader::Open(WriteThree("range.hdf5"));
  EXPECT_THROW(reader.Read(3), std::out_of_range);
  EXPECT_THROW(reader.Read(-1), std::out_of_range);
  EXPECT_NE(MessageOf([&] { reader.Read(3); }).find("demo index 3 out of range, the file has 3"),
            std::string::npos);
}

TEST(Hdf5DatasetTest, ReadOfDemoWithoutActionsNamesDemoAndDataset) {
  const std::string path = WriteThree("noactions.hdf5");
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  ASSERT_GE(H5Ldelete(file, "data/demo_1/actions", H5P_DEFAULT), 0);
  ASSERT_GE(H5Fclose(file), 0);
  const DatasetReader reader = DatasetReader::Open(path);
  EXPECT_NO_THROW(reader.Read(0));
  EXPECT_THROW(reader.Read(1), core::RuntimeError);
  const std::string message = MessageOf([&] { reader.Read(1); });
  EXPECT_NE(message.find(path + ": data/demo_1: dataset 'actions' is missing"), std::string::npos)
      << message;
}

TEST(Hdf5DatasetTest, DemosComeBackInNumericOrder) {
  const std::string path = TempPath("order.hdf5");
  {
    DatasetWriter writer = DatasetWriter::Create(path);
    for (int i = 0; i < 12; ++i) {
      Demo demo = MakeDemo(i, 1, 0, 0, 0, 1);
      demo.num_steps = 1 + i;  // the step count identifies the demo
      demo.actions.assign(demo.num_steps, static_cast<float>(i));
      writer.Write(demo);
    }
  }
  const DatasetReader reader = DatasetReader::Open(path);
  ASSERT_EQ(reader.size(), 12);
  for (int i = 0; i < 12; ++i) {
    const Demo demo = reader.Read(i);
    EXPECT_EQ(demo.num_steps, 1 + i);  // demo_10 must not land between demo_1 and demo_2
    EXPECT_EQ(demo.attributes.at("episode_id"), "ep" + std::to_string(i));
  }
}

TEST(Hdf5DatasetTest, ZeroStepDemoRoundTrips) {
  const std::string path = TempPath("empty.hdf5");
  const Demo demo = MakeDemo(4, 0, 16, 12, 2, 3);
  DatasetWriter::Create(path).Write(demo);
  ExpectSameDemo(demo, DatasetReader::Open(path).Read(0));
}

}  // namespace
}  // namespace anyact::learning

// The feature cache in the dataset layout: written beside a demo's frames, read back bit for bit
// with the backbone's id, replaced, skipped when a read asks for frames only, and refused when it
// does not fit the demo.

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "learning/datasets/hdf5_dataset.h"
#include "tests/support/message_of.h"

namespace anyact::learning {
namespace {

Demo FramedDemo(int steps) {
  Demo d;
  d.instruction = "put the bowl on the plate";
  d.embodiment = "arm7";
  d.num_steps = steps;
  d.action_dim = 1;
  d.actions.assign(size_t(steps), 0.25f);
  d.height = d.width = 4;
  d.frames.assign(size_t(steps) * 4 * 4 * 3, 7);
  return d;
}

PatchFeatures MakeFeatures(int steps, uint16_t base, const std::string& id = "00000000000000aa") {
  PatchFeatures f;
  f.num_patches = 3, f.dim = 2, f.backbone = id;
  for (int i = 0; i < steps * 6; ++i) f.half.push_back(uint16_t(base + i));
  return f;
}

std::string File(const std::string& name) {
  const std::string path = ::testing::TempDir() + "anyact_features_" + name;
  std::filesystem::remove(path);
  DatasetWriter w = DatasetWriter::Create(path);
  w.Write(FramedDemo(5));
  w.Write(FramedDemo(2));
  return path;
}

TEST(PatchFeaturesTest, RoundTripsBitForBitWithTheBackboneId) {
  const std::string path = File("roundtrip.hdf5");
  {
    DatasetWriter w = DatasetWriter::Append(path);
    w.WriteFeatures(1, MakeFeatures(2, 0x3c00));  // 1.0 in binary16, then its neighbours
  }
  const DatasetReader r = DatasetReader::Open(path);
  const Demo d = r.Read(1, {.frames = false, .features = true});
  EXPECT_EQ(d.features.num_patches, 3);
  EXPECT_EQ(d.features.dim, 2);
  EXPECT_EQ(d.features.backbone, "00000000000000aa");
  EXPECT_EQ(d.features.half, MakeFeatures(2, 0x3c00).half);
  EXPECT_TRUE(d.frames.empty()) << "frames were not asked for";
  EXPECT_EQ(r.Read(0, {.frames = false, .features = true}).features.num_patches, 0);
  EXPECT_EQ(r.Read(1).features.num_patches, 0) << "a plain read leaves the cache alone";
  EXPECT_EQ(r.Read(1).frames.size(), 2u * 4 * 4 * 3);
}

TEST(PatchFeaturesTest, ASecondCacheReplacesTheFirst) {
  const std::string path = File("replace.hdf5");
  {
    DatasetWriter w = DatasetWriter::Append(path);
    w.WriteFeatures(0, MakeFeatures(5, 1));
    w.WriteFeatures(0, MakeFeatures(5, 100, "00000000000000bb"));
  }
  const Demo d = DatasetReader::Open(path).Read(0, {.frames = false, .features = true});
  EXPECT_EQ(d.features.backbone, "00000000000000bb");
  EXPECT_EQ(d.features.half.front(), 100);
}

TEST(PatchFeaturesTest, ACacheOfTheWrongSizeIsRefusedNamingIt) {
  const std::string path = File("size.hdf5");
  DatasetWriter w = DatasetWriter::Append(path);
  const std::string why =
      testing::MessageOf<std::invalid_argument>([&] { w.WriteFeatures(0, MakeFeatures(4, 0)); });
  EXPECT_NE(why.find("obs/features"), std::string::npos) << why;
  EXPECT_NE(why.find("24 values"), std::string::npos) << why;
  PatchFeatures no_id = MakeFeatures(5, 0, "");
  EXPECT_NE(testing::MessageOf<std::invalid_argument>([&] {
              w.WriteFeatures(0, no_id);
            }).find("backbone id"),
            std::string::npos);
}

TEST(PatchFeaturesTest, TheBackboneIdFollowsTheFileBytes) {
  const std::string a = ::testing::TempDir() + "anyact_backbone_a", b = a + "b";
  std::ofstream(a) << "weights one";
  std::ofstream(b) << "weights two";
  EXPECT_EQ(BackboneId(a), BackboneId(a));
  EXPECT_NE(BackboneId(a), BackboneId(b));
  EXPECT_EQ(BackboneId(a).size(), 16u);
  EXPECT_NE(testing::MessageOf([&] { BackboneId(a + "missing"); }).find("missing"),
            std::string::npos);
}

}  // namespace
}  // namespace anyact::learning

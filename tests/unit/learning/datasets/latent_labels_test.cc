// Latent action labels in the dataset layout: written with a demo or added to an existing file,
// read back exactly, replaced, and rejected with the field named when they do not fit.

#include <hdf5.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "learning/datasets/hdf5_dataset.h"
#include "tests/support/message_of.h"

namespace anyact::learning {
namespace {

Demo ActionOnlyDemo(int steps) {
  Demo d;
  d.instruction = "put the bowl on the plate";
  d.embodiment = "arm7";
  d.num_steps = steps;
  d.action_dim = 2;
  d.actions.assign(static_cast<size_t>(steps) * 2, 0.5f);
  return d;
}

// Labels whose values depend on seed; history is the tokens k steps earlier, -1 before that.
LatentLabels MakeLabels(int steps, int seed, int k = 2) {
  LatentLabels l;
  l.num_tokens = 4, l.num_codes = 16, l.k = k, l.model = "lam/run" + std::to_string(seed);
  for (int t = 0; t < steps; ++t)
    for (int j = 0; j < 4; ++j) l.tokens.push_back((t * 5 + j * 3 + seed) % 16);
  for (int t = 0; t < steps; ++t)
    for (int j = 0; j < 4; ++j) l.history.push_back(t < k ? -1 : l.tokens[(t - k) * 4 + j]);
  return l;
}

void ExpectSameLabels(const LatentLabels& a, const LatentLabels& b) {
  EXPECT_EQ(a.num_tokens, b.num_tokens);
  EXPECT_EQ(a.num_codes, b.num_codes);
  EXPECT_EQ(a.k, b.k);
  EXPECT_EQ(a.model, b.model);
  EXPECT_EQ(a.tokens, b.tokens);
  EXPECT_EQ(a.history, b.history);
}

std::string TwoDemoFile(const std::string& name) {
  const std::string path = ::testing::TempDir() + "anyact_latent_" + name;
  std::filesystem::remove(path);
  DatasetWriter w = DatasetWriter::Create(path);
  w.Write(ActionOnlyDemo(5));
  w.Write(ActionOnlyDemo(7));
  return path;
}

TEST(LatentLabelsTest, AnUnlabelledDemoHasNoTokens) {
  const DatasetReader r = DatasetReader::Open(TwoDemoFile("none.hdf5"));
  EXPECT_EQ(r.Read(0).latent.num_tokens, 0);
  EXPECT_TRUE(r.Read(1).latent.tokens.empty());
}

TEST(LatentLabelsTest, LabelsAddedToAnExistingFileComeBackExactlyAndCanBeReplaced) {
  const std::string path = TwoDemoFile("add.hdf5");
  {
    DatasetWriter w = DatasetWriter::Append(path);
    w.WriteLatent(1, MakeLabels(7, 1));
  }
  {
    const DatasetReader r = DatasetReader::Open(path);
    EXPECT_EQ(r.Read(0).latent.num_tokens, 0);  // the other demo is untouched
    ExpectSameLabels(r.Read(1).latent, MakeLabels(7, 1));
    EXPECT_EQ(r.Read(1).actions, ActionOnlyDemo(7).actions);
  }
  {
    DatasetWriter w = DatasetWriter::Append(path);
    w.WriteLatent(1, MakeLabels(7, 9, 3));
    w.WriteLatent(0, MakeLabels(5, 4));
  }
  const DatasetReader r = DatasetReader::Open(path);
  ExpectSameLabels(r.Read(0).latent, MakeLabels(5, 4));
  ExpectSameLabels(r.Read(1).latent, MakeLabels(7, 9, 3));
}

TEST(LatentLabelsTest, LabelsWrittenWithTheDemoRoundTrip) {
  const std::string path = ::testing::TempDir() + "anyact_latent_with.hdf5";
  Demo d = ActionOnlyDemo(6);
  d.latent = MakeLabels(6, 2);
  DatasetWriter::Create(path).Write(d);
  ExpectSameLabels(DatasetReader::Open(path).Read(0).latent, MakeLabels(6, 2));
}

using anyact::testing::MessageOf;

TEST(LatentLabelsTest, LabelsThatDoNotFitAreRejectedNamingTheField) {
  DatasetWriter w = DatasetWriter::Append(TwoDemoFile("bad.hdf5"));
  EXPECT_NE(MessageOf([&] { w.WriteLatent(0, MakeLabels(7, 0)); }).find("tokens has 28 values"),
            std::string::npos);
  LatentLabels out_of_range = MakeLabels(5, 0);
  out_of_range.tokens[3] = 16;
  EXPECT_NE(MessageOf([&] { w.WriteLatent(0, out_of_range); }).find("outside [0, 16)"),
            std::string::npos);
  LatentLabels bad_history = MakeLabels(5, 0);
  bad_history.history[0] = -2;
  EXPECT_THROW(w.WriteLatent(0, bad_history), std::invalid_argument);
  EXPECT_THROW(w.WriteLatent(2, MakeLabels(5, 0)), std::out_of_range);
  Demo d = ActionOnlyDemo(4);
  d.latent = MakeLabels(3, 0);
  EXPECT_NE(MessageOf([&] { w.Write(d); }).find("latent: tokens has 12 values"), std::string::npos);
  w.Close();
}

TEST(LatentLabelsTest, AMalformedLatentGroupIsAnErrorNamingIt) {
  const std::string path = TwoDemoFile("malformed.hdf5");
  {
    DatasetWriter w = DatasetWriter::Append(path);
    w.WriteLatent(0, MakeLabels(5, 0));
  }
  // Drop the history, as a foreign or interrupted tool might leave it.
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  ASSERT_GE(H5Ldelete(file, "data/demo_0/latent/history", H5P_DEFAULT), 0);
  H5Fclose(file);
  const DatasetReader r = DatasetReader::Open(path);
  const std::string message = MessageOf([&] { r.Read(0); });
  EXPECT_NE(message.find("data/demo_0/latent: dataset 'history' is missing"), std::string::npos)
      << message;
  EXPECT_THROW(r.Read(0), core::RuntimeError);
}

}  // namespace
}  // namespace anyact::learning

// R2R-style splits: determinism, house separation, expert ground truth, and the VLN-CE files.

#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim_clients/planar_nav/episode_io.h"
#include "sim_clients/planar_nav/geodesic.h"

namespace anyact::sim::nav {
namespace {

SplitSpec Small(const std::string& name) {
  for (SplitSpec s : DefaultSplits(0.004)) {
    if (s.name == name) return s;
  }
  return {};
}

TEST(EpisodesTest, SameSpecGivesTheSameEpisodes) {
  const Split a = GenerateSplit(Small("train")), b = GenerateSplit(Small("train"));
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  ASSERT_FALSE(a.episodes.empty());
  for (size_t i = 0; i < a.episodes.size(); ++i) {
    EXPECT_EQ(a.episodes[i].start.position, b.episodes[i].start.position);
    EXPECT_EQ(a.episodes[i].goal, b.episodes[i].goal);
    EXPECT_EQ(a.episodes[i].instruction, b.episodes[i].instruction);
  }
}

TEST(EpisodesTest, UnseenHousesAreNeverTrainingHouses) {
  const auto specs = DefaultSplits(1.0);
  ASSERT_EQ(specs.size(), 3u);
  EXPECT_EQ(specs[0].episodes, 10819);
  EXPECT_EQ(specs[1].episodes, 778);
  EXPECT_EQ(specs[2].episodes, 1839);
  EXPECT_EQ(specs[0].houses, specs[1].houses);
  for (uint64_t h : specs[2].houses) {
    EXPECT_EQ(std::count(specs[0].houses.begin(), specs[0].houses.end(), h), 0);
  }
  // The generated episodes, not only the specs: the houses they are actually set in.
  auto houses = [](const std::string& split) {
    std::set<uint64_t> out;
    for (const Episode& e : GenerateSplit(Small(split)).episodes) out.insert(e.house_seed);
    return out;
  };
  const std::set<uint64_t> train = houses("train"), seen = houses("val_seen"),
                           unseen = houses("val_unseen");
  ASSERT_GT(unseen.size(), 1u);
  ASSERT_FALSE(seen.empty());
  for (uint64_t h : unseen) EXPECT_EQ(train.count(h), 0u) << "val_unseen episode in house " << h;
  const std::vector<uint64_t>& small_train = Small("train").houses;
  const std::set<uint64_t> train_spec(small_train.begin(), small_train.end());
  for (uint64_t h : seen) EXPECT_EQ(train_spec.count(h), 1u) << "val_seen house " << h;
}

// As in R2R, an id names one episode (one trajectory) of one split: never reused by another.
TEST(EpisodesTest, EpisodeAndTrajectoryIdsAreUniqueAcrossSplits) {
  std::set<uint64_t> episodes, trajectories;
  size_t count = 0;
  for (const char* name : {"train", "val_seen", "val_unseen"}) {
    std::set<uint64_t> mine;
    for (const Episode& e : GenerateSplit(Small(name)).episodes) {
      ++count;
      EXPECT_TRUE(episodes.insert(e.episode_id).second) << name << " episode " << e.episode_id;
      mine.insert(e.trajectory_id);
    }
    for (uint64_t t : mine)
      EXPECT_TRUE(trajectories.insert(t).second) << name << " trajectory " << t;
  }
  EXPECT_GT(count, 30u);
}

TEST(EpisodesTest, EveryEpisodeHasThreeInstructionsAndAnExpertThatStopsAtTheGoal) {
  const Split s = GenerateSplit(Small("val_unseen"));
  ASSERT_EQ(s.episodes.size(), static_cast<size_t>(Small("val_unseen").episodes));
  std::map<uint64_t, std::set<std::string>> by_path;
  for (const Episode& e : s.episodes) {
    by_path[e.trajectory_id].insert(e.instruction);
    EXPECT_GE(e.geodesic_distance, 5.0);
    EXPECT_LE(e.geodesic_distance, 25.0);
    ASSERT_GE(e.reference_path.size(), 2u);
    EXPECT_EQ(e.reference_path.front(), e.start.position);
    EXPECT_EQ(e.reference_path.back(), e.goal);
    const GroundTruth& gt = s.ground_truth.at(e.episode_id);
    ASSERT_FALSE(gt.actions.empty());
    EXPECT_EQ(gt.actions.back(), Action::kStop);
    EXPECT_EQ(gt.locations.size(), gt.actions.size() + 1);
    EXPECT_LT(Distance(gt.locations.back(), e.goal), 3.0);
  }
  // Split sizes need not divide by three (1,839 does not): only the last path may have fewer.
  const size_t last = by_path.rbegin()->first;
  for (const auto& [path, texts] : by_path) {
    const size_t expected = path == last ? s.episodes.size() - 3 * (by_path.size() - 1) : 3;
    EXPECT_EQ(texts.size(), expected) << "path " << path << " needs different instructions";
  }
}

TEST(EpisodeIoTest, FilesRoundTripAndBadFilesNameTheProblem) {
  const Split s = GenerateSplit(Small("val_seen"));
  const Vocabulary vocab = Vocabulary::Build(s.episodes);
  const std::string dir = ::testing::TempDir() + "anyact_episodes";
  WriteSplit(s, vocab, dir);
  Vocabulary read_vocab;
  const Split r = ReadSplit(dir, "val_seen", &read_vocab);
  EXPECT_EQ(read_vocab.words(), vocab.words());
  ASSERT_EQ(r.episodes.size(), s.episodes.size());
  for (size_t i = 0; i < r.episodes.size(); ++i) {
    EXPECT_EQ(r.episodes[i].instruction, s.episodes[i].instruction);
    EXPECT_EQ(r.episodes[i].start.position, s.episodes[i].start.position);
    EXPECT_EQ(r.episodes[i].reference_path, s.episodes[i].reference_path);
    EXPECT_EQ(r.ground_truth.at(r.episodes[i].episode_id).actions,
              s.ground_truth.at(s.episodes[i].episode_id).actions);
  }
  // A truncated file is named; so is a missing key.
  const std::string file = dir + "/val_seen/val_seen.json";
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  try {
    ReadSplit(dir, "val_seen");
    FAIL() << "a truncated file was read";
  } catch (const core::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("val_seen.json: not valid JSON"), std::string::npos)
        << e.what();
  }
  std::ofstream(file) << R"({"episodes": [{"episode_id": 1}]})";
  try {
    ReadSplit(dir, "val_seen");
    FAIL() << "a file without trajectory_id was read";
  } catch (const core::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("missing key 'trajectory_id'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ReadSplit(dir + "/nowhere", "val_seen"), core::RuntimeError);
}

TEST(EpisodeIoTest, VocabularyPadsAndMarksUnknownWords) {
  const Vocabulary v({"<PAD>", "<UNK>", "walk", "left"});
  const std::vector<int> t = v.Encode("Walk left, then fly.", 6);
  EXPECT_EQ(t, (std::vector<int>{2, 3, 1, 1, 0, 0}));
}

}  // namespace
}  // namespace anyact::sim::nav

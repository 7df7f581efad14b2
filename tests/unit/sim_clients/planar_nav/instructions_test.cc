// The R2R-style instruction generator: determinism, variety, grounding in the path (turns, door
// ordinals, colours, the goal) and R2R's length and vocabulary statistics over many paths.

#include <algorithm>
#include <cctype>
#include <numbers>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "sim_clients/planar_nav/geodesic.h"
#include "sim_clients/planar_nav/instructions.h"
#include "sim_clients/planar_nav/world.h"

namespace anyact::sim::nav {
namespace {

struct Sample {
  const FloorPlan* plan;
  std::vector<Vec2> path;
  double yaw;
  uint64_t seed;
};

// A free point anywhere in the house.
Vec2 FreePoint(const World& world, std::mt19937_64& rng) {
  const Rect b = world.plan().bounds;
  for (;;) {
    const Vec2 p{std::uniform_real_distribution<double>(b.min.x, b.max.x)(rng),
                 std::uniform_real_distribution<double>(b.min.y, b.max.y)(rng)};
    if (world.IsFree(p, 0.1)) return p;
  }
}

// R2R-like paths: `total` of them spread over the houses, 5-25 m of geodesic each.
std::vector<Sample> SamplePaths(const std::vector<FloorPlan>& plans, int total) {
  std::vector<Sample> samples;
  const int houses = static_cast<int>(plans.size());
  for (int h = 0; h < houses; ++h) {
    World world(plans[h]);
    NavGraph graph(plans[h]);
    std::mt19937_64 rng(1000 + h);
    const int want = total / houses + (h < total % houses ? 1 : 0);
    for (int k = 0; k < want;) {
      const Vec2 start = FreePoint(world, rng), goal = FreePoint(world, rng);
      GeodesicField field(graph, goal);
      const double d = field.DistanceFrom(start);
      if (d < 5 || d > 25) continue;
      const double yaw = std::uniform_real_distribution<double>(-3.14, 3.14)(rng);
      samples.push_back({&plans[h], field.PathFrom(start), yaw, 77u * h + k});
      ++k;
    }
  }
  return samples;
}

std::vector<FloorPlan> Houses(int n) {
  std::vector<FloorPlan> plans;
  for (int i = 1; i <= n; ++i) plans.push_back(GenerateFloorPlan(i));
  return plans;
}

// The words of all three instructions, each with a space either side, for whole-word search.
std::string AllWords(const FloorPlan& plan, const std::vector<Vec2>& path, double yaw,
                     uint64_t seed) {
  std::string out = " ";
  for (const std::string& t : GenerateInstructions(plan, path, yaw, seed)) {
    for (const std::string& w : Words(t)) out += w + " ";
  }
  return out;
}

bool Has(const std::string& words, const std::string& phrase) {
  return words.find(" " + phrase + " ") != std::string::npos;
}

// A hallway running east with rooms north of it, one door each at y = 2: an office (door at
// x = 2), a bedroom (x = 6) and a kitchen (x = 10).
FloorPlan ThreeRoomHouse() {
  FloorPlan plan;
  plan.rooms.push_back({RoomType::kHallway, "hallway", {{0, 0}, {12, 2}}, {}});
  plan.rooms.push_back({RoomType::kOffice, "office", {{0, 2}, {4, 6}}, {}});
  plan.rooms.push_back({RoomType::kBedroom, "bedroom", {{4, 2}, {8, 6}}, {}});
  plan.rooms.push_back({RoomType::kKitchen, "kitchen", {{8, 2}, {12, 6}}, {}});
  for (int r = 1; r <= 3; ++r) plan.doors.push_back({{4.0 * r - 2, 2}, 0, r});
  plan.bounds = {{0, 0}, {12, 6}};
  return plan;
}

TEST(InstructionTest, SameSeedSameTextAndOtherSeedsDiffer) {
  const std::vector<FloorPlan> plans = Houses(3);
  for (const Sample& s : SamplePaths(plans, 20)) {
    const auto a = GenerateInstructions(*s.plan, s.path, s.yaw, s.seed);
    EXPECT_EQ(a, GenerateInstructions(*s.plan, s.path, s.yaw, s.seed));
    EXPECT_NE(a, GenerateInstructions(*s.plan, s.path, s.yaw, s.seed + 1));
  }
}

TEST(InstructionTest, ThreeDifferentWellFormedInstructionsPerPath) {
  const std::vector<FloorPlan> plans = Houses(5);
  const std::vector<Sample> samples = SamplePaths(plans, 100);
  for (const Sample& s : samples) {
    const auto texts = GenerateInstructions(*s.plan, s.path, s.yaw, s.seed);
    ASSERT_EQ(texts.size(), 3u);
    EXPECT_EQ(std::set<std::string>(texts.begin(), texts.end()).size(), 3u) << texts[0];
    for (const std::string& t : texts) {
      ASSERT_FALSE(t.empty());
      EXPECT_TRUE(std::isupper(static_cast<unsigned char>(t[0]))) << t;
      EXPECT_EQ(t.back(), '.') << t;
      const long sentences = std::count(t.begin(), t.end(), '.');
      EXPECT_GE(sentences, 1) << t;
      EXPECT_LE(sentences, 4) << t;
      // No template syntax or doubled spaces left over.
      EXPECT_EQ(t.find_first_of("[]{}|$;"), std::string::npos) << t;
      EXPECT_EQ(t.find("  "), std::string::npos) << t;
      EXPECT_EQ(t.find(" ."), std::string::npos) << t;
    }
  }
  EXPECT_EQ(GenerateInstructions(plans[0], samples[0].path, 0, 1, {5}).size(), 5u);
  EXPECT_TRUE(GenerateInstructions(plans[0], {}, 0, 1).empty());
}

TEST(InstructionTest, NamesTheGoalRoomOrTheStopLandmark) {
  const std::vector<FloorPlan> plans = Houses(10);
  for (const Sample& s : SamplePaths(plans, 200)) {
    const FloorPlan& plan = *s.plan;
    const Vec2 goal = s.path.back();
    const int room = plan.RoomAt(goal);
    ASSERT_GE(room, 0);
    std::string landmark = "no landmark";  // the furniture nearest the goal in its room, <= 2.5 m
    double nearest = 2.5;
    for (const Furniture& f : plan.furniture) {
      if (f.room == room && Distance(f.center, goal) <= nearest) {
        nearest = Distance(f.center, goal), landmark = f.name;
      }
    }
    const std::string words = AllWords(plan, s.path, s.yaw, s.seed);
    EXPECT_TRUE(Has(words, plan.rooms[room].name) || Has(words, landmark)) << words;
  }
}

TEST(InstructionTest, LeftCornerSaysLeftAndRightCornerSaysRight) {
  const FloorPlan plan = ThreeRoomHouse();
  // East down the hallway, then north through the door into the bedroom: a left turn.
  const std::vector<Vec2> left = {{1, 1}, {6, 1}, {6, 4}};
  // The same walked back: south out of the bedroom, then west: a right turn.
  const std::vector<Vec2> right = {{6, 4}, {6, 1}, {1, 1}};
  for (uint64_t seed = 0; seed < 50; ++seed) {
    const std::string l = AllWords(plan, left, 0, seed);
    const std::string r = AllWords(plan, right, -std::numbers::pi / 2, seed);
    EXPECT_TRUE(Has(l, "left")) << l;
    EXPECT_FALSE(Has(l, "right")) << l;
    EXPECT_TRUE(Has(r, "right")) << r;
    EXPECT_FALSE(Has(r, "left")) << r;
  }
}

TEST(InstructionTest, StartingTheWrongWayTurnsAround) {
  const FloorPlan plan = ThreeRoomHouse();
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const std::string words = AllWords(plan, {{1, 1}, {6, 1}, {6, 4}}, std::numbers::pi, seed);
    EXPECT_TRUE(Has(words, "around")) << words;
  }
}

TEST(InstructionTest, CountsDoorsAlongTheHallway) {
  const FloorPlan plan = ThreeRoomHouse();
  // Past the office and bedroom doors, into the kitchen: the third (and last) door on the left.
  const std::vector<Vec2> path = {{0.5, 1}, {10, 1}, {10, 4}};
  std::string all;
  for (uint64_t seed = 0; seed < 40; ++seed) all += AllWords(plan, path, 0, seed);
  EXPECT_TRUE(Has(all, "third door") || Has(all, "last door"));
  EXPECT_FALSE(Has(all, "first door") || Has(all, "second door"));
  EXPECT_TRUE(Has(all, "office") || Has(all, "bedroom"));  // doors passed, not entered
  EXPECT_FALSE(Has(all, "right"));
}

TEST(InstructionTest, LandmarksGetColourWords) {
  FloorPlan plan = ThreeRoomHouse();
  // A red bed beside the hallway path and a blue sofa at the goal.
  plan.furniture.push_back({"bed", 0, {3, 1.6}, {0.8, 0.3}, 0.6, {190, 60, 70}});
  plan.furniture.push_back({"sofa", 2, {6, 5.3}, {0.9, 0.4}, 0.8, {60, 80, 160}});
  EXPECT_STREQ(ColourName({190, 60, 70}), "red");
  EXPECT_STREQ(ColourName({60, 80, 160}), "blue");
  EXPECT_STREQ(ColourName({40, 150, 50}), "green");
  EXPECT_STREQ(ColourName({20, 20, 20}), "black");
  std::string all;
  for (uint64_t seed = 0; seed < 30; ++seed)
    all += AllWords(plan, {{1, 1}, {6, 1}, {6, 4.5}}, 0, seed);
  EXPECT_TRUE(Has(all, "red bed"));
  EXPECT_TRUE(Has(all, "blue sofa"));
  EXPECT_FALSE(Has(all, "blue bed") || Has(all, "red sofa"));
}

TEST(InstructionTest, WordsSplitsPunctuationLikeR2R) {
  EXPECT_EQ(Words("Exit the bedroom, turn left. Wait by the 'red' bed!"),
            (std::vector<std::string>{"exit", "the", "bedroom", "turn", "left", "wait", "by", "the",
                                      "red", "bed"}));
  EXPECT_EQ(Words("You're done;stop-there."),
            (std::vector<std::string>{"you're", "done", "stop", "there"}));
  EXPECT_TRUE(Words(" ,. ").empty());
}

TEST(InstructionTest, LengthsAndVocabularyMatchR2R) {
  const std::vector<FloorPlan> plans = Houses(30);
  std::vector<size_t> lengths;
  std::set<std::string> vocabulary;
  for (const Sample& s : SamplePaths(plans, 1000)) {
    for (const std::string& t : GenerateInstructions(*s.plan, s.path, s.yaw, s.seed)) {
      const std::vector<std::string> words = Words(t);
      lengths.push_back(words.size());
      vocabulary.insert(words.begin(), words.end());
    }
  }
  ASSERT_EQ(lengths.size(), 3000u);
  std::sort(lengths.begin(), lengths.end());
  double mean = 0;
  for (size_t n : lengths) mean += static_cast<double>(n) / lengths.size();
  const size_t median = lengths[lengths.size() / 2];
  // R2R train: mean 26.3 words, median 24, p5-p95 12-47, vocabulary 2,540 over 14k instructions.
  EXPECT_GE(mean, 20);
  EXPECT_LE(mean, 32);
  EXPECT_GE(median, 18u);
  EXPECT_LE(median, 30u);
  EXPECT_LE(lengths[lengths.size() / 20], 16u) << "p5";        // terse instructions exist
  EXPECT_GE(lengths[lengths.size() * 19 / 20], 38u) << "p95";  // and thorough ones
  EXPECT_GE(vocabulary.size(), 300u);
}

}  // namespace
}  // namespace anyact::sim::nav

// Frame pairs: about one second between the two frames of a pair, per embodiment's clock.

#include "learning/lam/frame_pairs.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace anyact::learning::lam {
namespace {

TEST(FrameIntervalTest, TwentyHertzArmIsTwentyFrames) {
  const FramePairParams p;
  EXPECT_EQ(FrameInterval(FrameClock::Continuous(20), 200, p), 20);
  const auto pairs = SampleFramePairs(200, 20);
  ASSERT_EQ(pairs.size(), 180u);
  EXPECT_EQ(pairs.front(), (FramePair{0, 20}));
  EXPECT_EQ(pairs.back(), (FramePair{179, 199}));
}

TEST(FrameIntervalTest, TenHertzIsTenFramesAndRounds) {
  const FramePairParams p;
  EXPECT_EQ(FrameInterval(FrameClock::Continuous(10), 100, p), 10);
  EXPECT_EQ(FrameInterval(FrameClock::Continuous(10.4), 100, p), 10);
  EXPECT_EQ(FrameInterval(FrameClock::Continuous(10.6), 100, p), 11);
  // A 3 Hz recording gets 3 frames, as the paper's 3-5 for 3-5 Hz data.
  EXPECT_EQ(FrameInterval(FrameClock::Continuous(3), 100, p), 3);
}

TEST(FrameIntervalTest, NavigationAgentCountsSteps) {
  FramePairParams p;
  const FrameClock nav = ClockForEmbodiment("planar_nav", 5.0);
  EXPECT_TRUE(nav.discrete);
  // One step per frame at the default one step per second: the next frame.
  EXPECT_EQ(FrameInterval(nav, 40, p), 1);
  p.discrete_rate_hz = 4;
  EXPECT_EQ(FrameInterval(nav, 40, p), 4);
  const auto pairs = SampleFramePairs(40, 4, 2);
  ASSERT_EQ(pairs.size(), 18u);  // t = 0, 2, ..., 34
  EXPECT_EQ(pairs[1], (FramePair{2, 6}));
  EXPECT_EQ(pairs.back(), (FramePair{34, 38}));
  // An arm keeps its wall clock, and so does a navigating robot with continuous actions.
  EXPECT_FALSE(ClockForEmbodiment("arm7", 20).discrete);
  EXPECT_FALSE(ClockForEmbodiment("diff_drive", 5).discrete);
  // An embodiment without a spec is refused, not given a clock by guess.
  EXPECT_THROW(ClockForEmbodiment("no_such_robot", 20), core::ConfigError);
}

TEST(FrameIntervalTest, ClampedToTheEpisode) {
  const FramePairParams p;
  EXPECT_EQ(FrameInterval(FrameClock::Continuous(20), 8, p), 7);
  EXPECT_EQ(SampleFramePairs(8, 7), (std::vector<FramePair>{{0, 7}}));
  EXPECT_EQ(FrameInterval(FrameClock::Continuous(20), 1, p), 0);
  EXPECT_TRUE(SampleFramePairs(1, 0).empty());
  // A tiny window still spans one frame.
  FramePairParams short_window;
  short_window.window_s = 0.01;
  EXPECT_EQ(FrameInterval(FrameClock::Continuous(20), 100, short_window), 1);
}

TEST(FrameIntervalTest, BadConfigNamesKeyAndValue) {
  FramePairParams p;
  try {
    FrameInterval(FrameClock::Continuous(0), 100, p);
    FAIL() << "a zero rate was accepted";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("control_rate_hz=0"), std::string::npos) << e.what();
  }
  p.stride = 0;
  try {
    FrameInterval(FrameClock::Continuous(10), 100, p);
    FAIL() << "stride 0 was accepted";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("stride=0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace anyact::learning::lam

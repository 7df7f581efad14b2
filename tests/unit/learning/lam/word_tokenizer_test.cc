// The word-level tokenizer: sorted vocabulary, begin/unknown/padding ids, save and load.

#include "learning/lam/word_tokenizer.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"

namespace anyact::learning::lam {
namespace {

TEST(WordTokenizerTest, SortedVocabularyAndEncoding) {
  const auto tok = WordTokenizer::Build({"Walk to the kitchen.", "turn LEFT, then walk"});
  // kitchen left the then to turn walk -> ids 3..9, whatever the input order.
  EXPECT_EQ(tok.size(), 10);
  EXPECT_EQ(tok.words().front(), "kitchen");
  EXPECT_EQ(tok.Encode("Walk the garden", 6), (std::vector<int64_t>{2, 9, 5, 1, 0, 0}));
  EXPECT_EQ(tok.Encode("walk walk walk walk", 3), (std::vector<int64_t>{2, 9, 9}));
  EXPECT_EQ(tok.Encode("", 2), (std::vector<int64_t>{WordTokenizer::kBegin, WordTokenizer::kPad}));
  const auto reversed = WordTokenizer::Build({"turn LEFT, then walk", "Walk to the kitchen."});
  EXPECT_EQ(reversed.words(), tok.words());
  EXPECT_EQ(WordTokenizer::Build({"a a b"}, 2).words(), (std::vector<std::string>{"a"}));
}

TEST(WordTokenizerTest, SaveLoadRoundTripAndBadFile) {
  const auto tok = WordTokenizer::Build({"pick up the red block", "open the drawer"});
  const std::string path = ::testing::TempDir() + "anyact_vocab.txt";
  tok.Save(path);
  const auto back = WordTokenizer::Load(path);
  EXPECT_EQ(back.words(), tok.words());
  EXPECT_EQ(back.Encode("open the red box", 6), tok.Encode("open the red box", 6));
  std::ofstream(path) << "red\nred\n";
  EXPECT_THROW(WordTokenizer::Load(path), core::RuntimeError);
  std::filesystem::remove(path);
  EXPECT_THROW(WordTokenizer::Load(path), core::RuntimeError);
}

}  // namespace
}  // namespace anyact::learning::lam

// The hint for a misspelt name: the nearest name within a small edit distance, or none.

#include "scene/did_you_mean.h"

#include <gtest/gtest.h>

namespace a3 {
namespace {

const std::vector<std::string_view> kNames = {"cloth",    "cloth-bw", "chain", "drape",
                                              "drape-bw", "flag",     "heap",  "rope"};

TEST(DidYouMean, OneEditOfAShortNameAndTwoOfALongOne) {
  EXPECT_EQ(didYouMean("clth", kNames), " (did you mean 'cloth'?)");         // a deletion
  EXPECT_EQ(didYouMean("clotth", kNames), " (did you mean 'cloth'?)");       // an insertion
  EXPECT_EQ(didYouMean("flog", kNames), " (did you mean 'flag'?)");          // a substitution
  EXPECT_EQ(didYouMean("drpae-bw", kNames), " (did you mean 'drape-bw'?)");  // a swap
  EXPECT_EQ(didYouMean("CLOTH", kNames), " (did you mean 'cloth'?)");        // case
  EXPECT_EQ(didYouMean("cloht-b", kNames), " (did you mean 'cloth-bw'?)");   // two edits
}

TEST(DidYouMean, NothingWhenFarTiedExactOrHuge) {
  EXPECT_EQ(didYouMean("fl", kNames), "");     // two edits from a four-letter name
  EXPECT_EQ(didYouMean("hop", kNames), "");    // two edits from heap and from rope
  EXPECT_EQ(didYouMean("cloth", kNames), "");  // the name itself
  EXPECT_EQ(didYouMean("zzzzzz", kNames), "");
  EXPECT_EQ(didYouMean(std::string(100000, 'c'), kNames), "");
  EXPECT_EQ(didYouMean("", kNames), "");
  EXPECT_EQ(didYouMean("clth", {}), "");
}

TEST(DidYouMean, ATieBetweenTwoNamesSuggestsNeither) {
  EXPECT_EQ(didYouMean("drape-b", kNames), " (did you mean 'drape-bw'?)");
  EXPECT_EQ(didYouMean("abc", {"abd", "abe"}), "");  // one substitution from either
}

TEST(DidYouMean, OneOrTwoLettersOnlyByCase) {
  EXPECT_EQ(didYouMean("c", {"type", "k"}), "");
  EXPECT_EQ(didYouMean("K", {"type", "k"}), " (did you mean 'k'?)");
}

}  // namespace
}  // namespace a3

#include "io/config/suggestion.hpp"

#include <gtest/gtest.h>

namespace vesicle {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("eps", "eps"), 0);
  EXPECT_EQ(edit_distance("epss", "eps"), 1);   // deletion
  EXPECT_EQ(edit_distance("tend", "t_end"), 1);  // insertion
  EXPECT_EQ(edit_distance("t_ned", "t_end"), 1); // adjacent swap
  EXPECT_EQ(edit_distance("k3", "k1"), 1);       // substitution
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
}

TEST(NearestNames, SuggestsCloseMisspellings) {
  const std::vector<std::string> names{"eps", "m", "t_end", "tau", "k1", "k2", "Re", "seed"};
  EXPECT_EQ(nearest_names("epss", names), std::vector<std::string>{"eps"});
  EXPECT_EQ(nearest_names("tend", names), std::vector<std::string>{"t_end"});
  EXPECT_EQ(nearest_names("t_ned", names), std::vector<std::string>{"t_end"});
  EXPECT_EQ(nearest_names("RE", names), std::vector<std::string>{"Re"});
  EXPECT_EQ(nearest_names("k3", names), (std::vector<std::string>{"k1", "k2"}));
}

TEST(NearestNames, SuggestsNothingFarOrExact) {
  const std::vector<std::string> names{"eps", "m", "t_end"};
  EXPECT_TRUE(nearest_names("x", names).empty());  // one letter off a one-letter name
  EXPECT_TRUE(nearest_names("reynolds_number", names).empty());
  EXPECT_TRUE(nearest_names("eps", names).empty());
}

TEST(DidYouMean, RendersOneOrSeveralNames) {
  EXPECT_EQ(did_you_mean("epss", {"eps", "m"}), " (did you mean 'eps'?)");
  EXPECT_EQ(did_you_mean("k3", {"k1", "k2"}), " (did you mean 'k1' or 'k2'?)");
  EXPECT_EQ(did_you_mean("k9", {"k1", "k2", "k3"}), " (did you mean 'k1', 'k2' or 'k3'?)");
  EXPECT_EQ(did_you_mean("torsu", {"torus"}, '"'), " (did you mean \"torus\"?)");
  EXPECT_EQ(did_you_mean("zzzz", {"eps"}), "");
}

}  // namespace
}  // namespace vesicle

// The key listing of `vesicle config --list` and the committed docs/configuration.md.
#include "io/config/config_reference.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "time/simulation_keys.hpp"

namespace vesicle {
namespace {

TEST(ListKeys, ShowsEveryKeyWithTypeDefaultRangeUnitAndDoc) {
  const std::string text = list_keys(simulation_schema());
  for (const KeyDeclaration& key : simulation_schema().keys()) {
    EXPECT_NE(text.find("  " + key.name + " "), std::string::npos) << key.name;
    EXPECT_NE(text.find(key.doc), std::string::npos) << key.name;
  }
  for (const std::string& group : simulation_schema().groups()) {
    EXPECT_NE(text.find("\n" + group + "\n"), std::string::npos) << group;
  }
  // One aligned row: name, type, default, range, unit, doc.
  std::istringstream lines(text);
  std::string line;
  bool found_eps = false;
  while (std::getline(lines, line)) {
    if (line.rfind("  eps ", 0) != 0) continue;
    found_eps = true;
    std::istringstream words(line);
    std::string name, type, default_value, op, bound, unit;
    words >> name >> type >> default_value >> op >> bound >> unit;
    EXPECT_EQ(type, "real");
    EXPECT_EQ(default_value, "0.02");
    EXPECT_EQ(op + " " + bound, "> 0");
    EXPECT_EQ(unit, "1");
  }
  EXPECT_TRUE(found_eps) << text;
  EXPECT_NE(text.find("icosphere|ellipsoid|torus|file"), std::string::npos);
  EXPECT_NE(text.find("checks across keys"), std::string::npos);
}

TEST(MarkdownReference, HasOneRowPerKey) {
  const std::string text = markdown_reference(simulation_schema());
  for (const KeyDeclaration& key : simulation_schema().keys()) {
    EXPECT_NE(text.find("| `" + key.name + "` | " + std::string(type_name(key.type)) + " |"),
              std::string::npos)
        << key.name;
  }
  EXPECT_NE(text.find("| `eps` | real | `0.02` | > 0 | 1 | "), std::string::npos);
  EXPECT_NE(text.find("## Initial condition\n"), std::string::npos);
}

// docs/configuration.md is the generated reference. On a mismatch the generated text is written
// next to this test's binary; copy it over the committed file.
TEST(MarkdownReference, MatchesTheCommittedDocs) {
  const std::filesystem::path committed =
      std::filesystem::path(VESICLE_TEST_DATA_DIR) / ".." / ".." / "docs" / "configuration.md";
  std::ifstream stream(committed);
  std::ostringstream contents;
  if (stream.good()) contents << stream.rdbuf();
  const std::string generated = markdown_reference(simulation_schema());
  if (contents.str() != generated) {
    const std::filesystem::path fresh = std::filesystem::absolute("configuration.md");
    std::ofstream(fresh) << generated;
    FAIL() << committed << " is missing or out of date with the key declarations (src/time/simulation_keys.cpp)."
           << " Regenerate it: cp " << fresh << " " << committed;
  }
}

}  // namespace
}  // namespace vesicle

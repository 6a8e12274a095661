// to_toml writes every key with its value and origin, and reads back to the same Config.
#include "io/config/config_writer.hpp"

#include <gtest/gtest.h>

#include "time/simulation_keys.hpp"
#include "config_test_support.hpp"
#include "io/config/config_reader.hpp"

namespace vesicle {
namespace {

using testing::config_data;

void expect_same_values(const Config& a, const Config& b) {
  for (const KeyDeclaration& key : a.schema().keys()) {
    EXPECT_EQ(a.value(key.name), b.value(key.name)) << key.name;
  }
}

TEST(ToToml, ParsesBackToTheSameConfig) {
  Config c = read_config(simulation_schema(), config_data("good.toml"),
                         {"eps=0.1", "m=3.3333333333333335e-4", "H0_2=-1e-300", "alpha=7",
                          "mesh_file=weird \\ \"path\"\ttab", "seed=9007199254740993"});
  const std::string text = to_toml(c);
  Config back(simulation_schema());
  apply_toml_text(back, text, "config.toml");
  expect_same_values(c, back);
  EXPECT_EQ(back.get_real("m"), 3.3333333333333335e-4);
  EXPECT_EQ(back.get_string("mesh_file"), "weird \\ \"path\"\ttab");
  EXPECT_EQ(back.get_int("seed"), 9007199254740993);
  // Every key is written, so every origin of the read-back config is the written file.
  for (const KeyDeclaration& key : back.schema().keys()) {
    EXPECT_EQ(back.origin(key.name).kind, ConfigOrigin::Kind::file) << key.name;
  }
}

TEST(ToToml, DefaultsParseBackToo) {
  const Config c(simulation_schema());
  Config back(simulation_schema());
  apply_toml_text(back, to_toml(c), "config.toml");
  expect_same_values(c, back);
}

TEST(ToToml, CommentsEachKeyWithDocUnitAndOrigin) {
  Config c(simulation_schema());
  apply_toml_text(c, "\n\neps = 0.03\n", "run.toml");
  apply_override(c, "Re=1");
  const std::string text = to_toml(c);
  const KeyDeclaration& eps = *simulation_schema().find("eps");
  EXPECT_NE(text.find("# " + eps.doc + " [unit: 1] (from run.toml:3)\neps = 0.03\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("(from --set Re=1)\nRe = 1.0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("(default)\nm = 0.001\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# ---- surface ----\n"), std::string::npos);
  EXPECT_NE(text.find("# ---- initial condition ----\n"), std::string::npos);
  EXPECT_NE(text.find("gl_normal_force = true\n"), std::string::npos);
  EXPECT_NE(text.find("surface = \"icosphere\"\n"), std::string::npos);
}

TEST(ToToml, KeepsControlCharactersOutOfComments) {
  Config c(simulation_schema());
  apply_override(c, "mesh_file=a\nb");
  const std::string text = to_toml(c);
  EXPECT_NE(text.find("(from --set mesh_file=a b)\nmesh_file = \"a\\nb\"\n"), std::string::npos)
      << text;
  Config back(simulation_schema());
  apply_toml_text(back, text, "config.toml");
  EXPECT_EQ(back.get_string("mesh_file"), "a\nb");
}

}  // namespace
}  // namespace vesicle

// ConfigSchema declarations, ValueRange, and the Config that holds resolved values.
#include "io/config/config_schema.hpp"

#include <gtest/gtest.h>

#include "config_test_support.hpp"
#include "io/config/config.hpp"

namespace vesicle {
namespace {

using testing::error_message;

ConfigSchema small_schema() {
  ConfigSchema s;
  s.begin_group("model");
  s.declare_real("eps", 0.02, ValueRange::greater_than(0), "1", "interface width");
  s.declare_integer("level", 4, ValueRange::closed(0, 8), "", "refinement level");
  s.begin_group("scheme");
  s.declare_boolean("gl_normal_force", true, "include the GL normal force");
  s.declare_string("mesh_file", "", "mesh path");
  s.declare_choice("surface", "icosphere", {"icosphere", "torus"}, "initial surface");
  s.add_check("eps < 1", [](const Config& c) {
    VESICLE_CHECK(c.get_real("eps") < 1, "eps must be < 1: " << c.describe("eps"));
  });
  return s;
}

TEST(ValueRange, ContainsAndDescribe) {
  EXPECT_TRUE(ValueRange::any().contains(-1e300));
  EXPECT_EQ(ValueRange::any().describe(), "any");
  EXPECT_FALSE(ValueRange::greater_than(0).contains(0));
  EXPECT_TRUE(ValueRange::greater_than(0).contains(1e-300));
  EXPECT_EQ(ValueRange::greater_than(0).describe(), "> 0");
  EXPECT_TRUE(ValueRange::at_least(0).contains(0));
  EXPECT_EQ(ValueRange::at_least(0).describe(), ">= 0");
  EXPECT_FALSE(ValueRange::less_than(-10).contains(-10));
  EXPECT_EQ(ValueRange::less_than(-10).describe(), "< -10");
  EXPECT_EQ(ValueRange::at_most(0.5).describe(), "<= 0.5");
  EXPECT_TRUE(ValueRange::closed(1, 12).contains(12));
  EXPECT_FALSE(ValueRange::closed(1, 12).contains(13));
  EXPECT_EQ(ValueRange::closed(1, 12).describe(), "in [1, 12]");
  EXPECT_EQ(ValueRange::greater_than(0).and_at_most(1).describe(), "in (0, 1]");
  EXPECT_FALSE(ValueRange::at_least(0).and_less_than(1).contains(1));
}

TEST(ConfigValue, FormatsForMessagesAndToml) {
  EXPECT_EQ(format_value(ConfigValue{-1.0}), "-1");
  EXPECT_EQ(format_toml_value(ConfigValue{-1.0}), "-1.0");
  EXPECT_EQ(format_value(ConfigValue{1e-8}), "1e-8");
  EXPECT_EQ(format_value(ConfigValue{0.02}), "0.02");
  EXPECT_EQ(format_value(ConfigValue{std::int64_t{4}}), "4");
  EXPECT_EQ(format_value(ConfigValue{true}), "true");
  EXPECT_EQ(format_value(ConfigValue{std::string("a\"b\\c\n")}), "\"a\\\"b\\\\c\\n\"");
}

TEST(ConfigSchema, KeepsDeclarationOrderAndGroups) {
  const ConfigSchema s = small_schema();
  EXPECT_EQ(s.names(),
            (std::vector<std::string>{"eps", "level", "gl_normal_force", "mesh_file", "surface"}));
  EXPECT_EQ(s.groups(), (std::vector<std::string>{"model", "scheme"}));
  ASSERT_NE(s.find("level"), nullptr);
  EXPECT_EQ(s.find("level")->group, "model");
  EXPECT_EQ(s.find("level")->type, ValueType::integer);
  EXPECT_EQ(s.find("surface")->allowed_values(), "icosphere, torus");
  EXPECT_EQ(s.find("nope"), nullptr);
}

TEST(ConfigSchema, RejectsBadDeclarations) {
  ConfigSchema s = small_schema();
  EXPECT_NE(error_message([&] { s.declare_real("eps", 1, {}, "1", "again"); })
                .find("key 'eps' declared twice"),
            std::string::npos);
  EXPECT_NE(error_message([&] { s.declare_real("tau", -1, ValueRange::greater_than(0), "1", "dt"); })
                .find("the default of key 'tau' = -1 is out of range: expected > 0"),
            std::string::npos);
  EXPECT_NE(error_message([&] { s.declare_choice("shape", "x", {"a", "b"}, "doc"); })
                .find("the default of key 'shape' = \"x\" is not an allowed value"),
            std::string::npos);
  EXPECT_NE(error_message([&] { s.declare_real("a.b", 1, {}, "1", "doc"); })
                .find("invalid key name 'a.b'"),
            std::string::npos);
  EXPECT_NE(error_message([&] { s.declare_real("x", 1, {}, "1", "two\nlines"); })
                .find("must be one non-empty line"),
            std::string::npos);
  EXPECT_NE(error_message([&] { s.declare_real("y", 1, {}, "1", ""); })
                .find("must be one non-empty line"),
            std::string::npos);
}

TEST(Config, StartsFromTheDefaults) {
  const Config c(small_schema());
  EXPECT_EQ(c.get_real("eps"), 0.02);
  EXPECT_EQ(c.get_int("level"), 4);
  EXPECT_TRUE(c.get_bool("gl_normal_force"));
  EXPECT_EQ(c.get_string("mesh_file"), "");
  EXPECT_EQ(c.get_string("surface"), "icosphere");
  EXPECT_EQ(c.origin("eps").kind, ConfigOrigin::Kind::default_value);
  EXPECT_EQ(c.describe("eps"), "eps = 0.02 (default)");
}

TEST(Config, GettersRejectUndeclaredKeysAndOtherTypes) {
  const Config c(small_schema());
  EXPECT_NE(error_message([&] { c.get_real("epss"); })
                .find("Config::get_real: undeclared key 'epss' (did you mean 'eps'?)"),
            std::string::npos);
  EXPECT_NE(error_message([&] { c.get_real("level"); })
                .find("Config::get_real: key 'level' is declared as integer, not real"),
            std::string::npos);
  EXPECT_NE(error_message([&] { c.get_int("eps"); })
                .find("key 'eps' is declared as real, not integer"),
            std::string::npos);
  EXPECT_NE(error_message([&] { c.get_bool("surface"); })
                .find("key 'surface' is declared as choice, not boolean"),
            std::string::npos);
  EXPECT_NE(error_message([&] { c.get_string("gl_normal_force"); })
                .find("key 'gl_normal_force' is declared as boolean, not string"),
            std::string::npos);
}

TEST(Config, SetChecksRangeAndChoicesAndRecordsTheOrigin) {
  Config c(small_schema());
  c.set("eps", 0.5, ConfigOrigin::from_file("run.toml", 7));
  EXPECT_EQ(c.get_real("eps"), 0.5);
  EXPECT_EQ(c.origin("eps").location(), "run.toml:7");
  EXPECT_EQ(c.describe("eps"), "eps = 0.5 (run.toml:7)");

  EXPECT_EQ(error_message([&] { c.set("level", std::int64_t{9}, ConfigOrigin::from_file("a.toml", 2)); }),
            "a.toml:2: key 'level' = 9 is out of range: expected in [0, 8]");
  EXPECT_EQ(error_message([&] {
              c.set("surface", std::string("tours"), ConfigOrigin::from_command_line("surface=tours"));
            }),
            "--set surface=tours: key 'surface' = \"tours\" is not an allowed value (did you mean "
            "\"torus\"?): expected one of icosphere, torus");
  EXPECT_EQ(error_message([&] { c.set("epss", 1.0, ConfigOrigin::from_file("a.toml", 3)); }),
            "a.toml:3: unknown key 'epss' (did you mean 'eps'?)");
  // A value of another alternative than the declared type is a programming error.
  EXPECT_NE(error_message([&] { c.set("eps", std::int64_t{1}, ConfigOrigin::from_default()); })
                .find("key 'eps' is declared as real"),
            std::string::npos);
  // Failed sets leave the previous value.
  EXPECT_EQ(c.get_int("level"), 4);
  EXPECT_EQ(c.get_string("surface"), "icosphere");
}

TEST(Config, RunsCrossKeyChecks) {
  Config c(small_schema());
  EXPECT_NO_THROW(c.check_constraints());
  c.set("eps", 2.0, ConfigOrigin::from_command_line("eps=2"));
  EXPECT_EQ(error_message([&] { c.check_constraints(); }), "eps must be < 1: eps = 2 (--set eps=2)");
}

TEST(Config, OwnsItsSchema) {
  const Config c = [] { return Config(small_schema()); }();  // the schema is a temporary
  EXPECT_EQ(c.schema().keys().size(), 5u);
  EXPECT_EQ(c.get_real("eps"), 0.02);
}

}  // namespace
}  // namespace vesicle

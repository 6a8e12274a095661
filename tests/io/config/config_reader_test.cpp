// Reading configuration files and --set overrides against the simulation schema: every error
// names the file, the line and the key.
#include "io/config/config_reader.hpp"

#include <gtest/gtest.h>

#include "time/simulation_keys.hpp"
#include "config_test_support.hpp"

namespace vesicle {
namespace {

using testing::config_data;
using testing::error_message;

// The message of reading tests/data/config/<name> into a default simulation Config.
std::string file_error(const std::string& name) {
  Config config(simulation_schema());
  return error_message([&] { apply_toml_file(config, config_data(name)); });
}

std::string override_error(const std::string& assignment) {
  Config config(simulation_schema());
  return error_message([&] { apply_override(config, assignment); });
}

TEST(ConfigReader, ReadsAGoodFile) {
  const std::string path = config_data("good.toml");
  const Config c = read_config(simulation_schema(), path, {});
  EXPECT_EQ(c.get_string("surface"), "ellipsoid");
  EXPECT_EQ(c.get_int("level"), 3);
  EXPECT_EQ(c.get_real("ellipsoid_a"), 1.5);
  EXPECT_EQ(c.get_real("Re"), 1.0);  // written as the integer 1
  EXPECT_EQ(c.get_real("k2"), 0.5);
  EXPECT_EQ(c.get_real("H0_1"), -0.25);
  EXPECT_EQ(c.get_string("initial_phase"), "phi1");
  EXPECT_EQ(c.get_int("n_gaussians"), 210);
  EXPECT_EQ(c.get_int("seed"), 42);
  EXPECT_EQ(c.get_real("tau"), 5e-4);
  EXPECT_EQ(c.get_real("t_end"), 2.0);
  EXPECT_FALSE(c.get_bool("gl_normal_force"));
  EXPECT_EQ(c.get_string("shape_operator"), "projected_normal");
  EXPECT_EQ(c.get_string("mesh_file"), "meshes/a \"quoted\" name.off");
  // Untouched keys keep the paper's defaults.
  EXPECT_EQ(c.get_real("eps"), 0.02);
  EXPECT_EQ(c.get_real("m"), 0.001);
  EXPECT_EQ(c.origin("eps").kind, ConfigOrigin::Kind::default_value);
  // Origins are file:line.
  EXPECT_EQ(c.origin("surface").location(), path + ":2");
  EXPECT_EQ(c.origin("Re").location(), path + ":5");
  EXPECT_EQ(c.origin("mesh_file").location(), path + ":15");
}

TEST(ConfigReader, DefaultsAreThePapersValues) {
  const Config c = read_config(simulation_schema(), std::nullopt, {});
  EXPECT_EQ(c.get_string("model"), "full");
  EXPECT_EQ(c.get_string("surface"), "icosphere");
  EXPECT_EQ(c.get_int("level"), 4);
  EXPECT_EQ(c.get_real("radius"), 1.0);
  EXPECT_EQ(c.get_real("eps"), 0.02);
  EXPECT_EQ(c.get_real("m"), 1e-3);
  EXPECT_EQ(c.get_real("sigma"), 1.0);
  EXPECT_EQ(c.get_real("Re"), 3.0);
  EXPECT_EQ(c.get_real("gamma"), 0.0);
  EXPECT_EQ(c.get_real("k1"), 0.02);
  EXPECT_EQ(c.get_real("k2"), 0.02);
  EXPECT_EQ(c.get_real("H0_1"), 0.0);
  EXPECT_EQ(c.get_real("H0_2"), 0.0);
  EXPECT_EQ(c.get_string("initial_phase"), "phi0");
  EXPECT_EQ(c.get_real("alpha"), 100.0);
  EXPECT_EQ(c.get_real("beta"), 100.0);
  EXPECT_EQ(c.get_int("n_gaussians"), 0);
  EXPECT_EQ(c.get_real("tau"), 1e-3);
  EXPECT_EQ(c.get_real("K0"), -10.0);
  EXPECT_EQ(c.get_real("t_max"), 500.0);
  EXPECT_EQ(c.get_int("max_steps"), 0);
  EXPECT_TRUE(c.get_bool("gl_normal_force"));
  EXPECT_EQ(c.get_int("quadrature_degree"), 8);
}

TEST(ConfigReader, UnknownKeyNamesFileLineAndNearestKey) {
  EXPECT_EQ(file_error("unknown_key.toml"),
            config_data("unknown_key.toml") + ":3: unknown key 'epss' (did you mean 'eps'?)");
  EXPECT_EQ(file_error("misspelt_tend.toml"),
            config_data("misspelt_tend.toml") + ":2: unknown key 'tend' (did you mean 't_end'?)");
  EXPECT_EQ(file_error("misspelt_t_ned.toml"),
            config_data("misspelt_t_ned.toml") + ":3: unknown key 't_ned' (did you mean 't_end'?)");
  EXPECT_EQ(file_error("unrelated_key.toml"),
            config_data("unrelated_key.toml") +
                ":1: unknown key 'totally_unrelated_name' (run `vesicle config --list` for the "
                "declared keys)");
}

TEST(ConfigReader, WrongTypeNamesExpectedAndGiven) {
  EXPECT_EQ(file_error("wrong_type.toml"),
            config_data("wrong_type.toml") +
                ":2: key 'eps' expects a real number, got string \"abc\"");
  EXPECT_EQ(file_error("real_for_integer.toml"),
            config_data("real_for_integer.toml") + ":1: key 'level' expects an integer, got real 4.5");
  EXPECT_EQ(file_error("integer_for_boolean.toml"),
            config_data("integer_for_boolean.toml") +
                ":1: key 'gl_normal_force' expects a boolean (true or false), got integer 1");
  EXPECT_EQ(file_error("infinite_real.toml"),
            config_data("infinite_real.toml") + ":1: key 'eps' expects a finite real number, got real inf");
}

TEST(ConfigReader, OutOfRangeNamesTheRange) {
  EXPECT_EQ(file_error("out_of_range.toml"),
            config_data("out_of_range.toml") + ":4: key 'eps' = -1 is out of range: expected > 0");
  EXPECT_EQ(file_error("out_of_range_upper.toml"),
            config_data("out_of_range_upper.toml") + ":1: key 'K0' = 5 is out of range: expected < 0");
}

TEST(ConfigReader, UnknownChoiceListsTheAllowedOnes) {
  EXPECT_EQ(file_error("unknown_choice.toml"),
            config_data("unknown_choice.toml") +
                ":1: key 'surface' = \"sphere\" is not an allowed value: expected one of icosphere, "
                "ellipsoid, torus, file");
  EXPECT_EQ(file_error("misspelt_choice.toml"),
            config_data("misspelt_choice.toml") +
                ":1: key 'surface' = \"icosphre\" is not an allowed value (did you mean "
                "\"icosphere\"?): expected one of icosphere, ellipsoid, torus, file");
}

TEST(ConfigReader, RejectsTablesDottedKeysAndArrays) {
  const std::string table = file_error("nested_table.toml");
  EXPECT_NE(table.find(config_data("nested_table.toml") + ":2: 'model' is a table: nested tables "
                                                          "and dotted keys are not supported"),
            std::string::npos)
      << table;
  const std::string dotted = file_error("dotted_key.toml");
  EXPECT_NE(dotted.find(config_data("dotted_key.toml") + ":2: 'time' is a table"), std::string::npos)
      << dotted;
  EXPECT_EQ(file_error("array_value.toml"),
            config_data("array_value.toml") + ":1: key 'eps' expects a real number, got an array");
}

TEST(ConfigReader, SyntaxErrorsCarryLineAndColumn) {
  const std::string syntax = file_error("syntax_error.toml");
  EXPECT_EQ(syntax.rfind(config_data("syntax_error.toml") + ":2:", 0), 0u) << syntax;
  const std::string duplicate = file_error("duplicate_key.toml");
  EXPECT_EQ(duplicate.rfind(config_data("duplicate_key.toml") + ":2:", 0), 0u) << duplicate;
  EXPECT_NE(duplicate.find("eps"), std::string::npos) << duplicate;
}

TEST(ConfigReader, MissingFileIsAnError) {
  EXPECT_NE(file_error("does_not_exist.toml")
                .find("cannot read configuration file '" + config_data("does_not_exist.toml") +
                      "': No such file or directory"),
            std::string::npos);
}

TEST(ConfigReader, TextDocumentsUseTheGivenSourceName) {
  Config c(simulation_schema());
  apply_toml_text(c, "eps = 0.05\n", "inline");
  EXPECT_EQ(c.get_real("eps"), 0.05);
  EXPECT_EQ(c.origin("eps").location(), "inline:1");
  EXPECT_EQ(error_message([&] { apply_toml_text(c, "\nlevel = -1\n", "inline"); }),
            "inline:2: key 'level' = -1 is out of range: expected in [0, 8]");
}

TEST(ConfigReader, AFailingDocumentChangesNothing) {
  Config c(simulation_schema());
  EXPECT_FALSE(error_message([&] { apply_toml_text(c, "eps = 0.05\nlevel = 99\n", "inline"); })
                   .empty());
  EXPECT_EQ(c.get_real("eps"), 0.02);
  EXPECT_EQ(c.origin("eps").kind, ConfigOrigin::Kind::default_value);
}

TEST(ConfigOverride, AppliesByType) {
  Config c(simulation_schema());
  apply_override(c, "t_end=0.01");
  apply_override(c, " level = 5 ");
  apply_override(c, "Re=1");          // an integer for a real
  apply_override(c, "H0_1=+0.5");
  apply_override(c, "tau=1e-4");
  apply_override(c, "gl_normal_force=false");
  apply_override(c, "surface=torus");
  apply_override(c, "shape_operator=\"p2_map\"");
  apply_override(c, "mesh_file='a b.off'");
  apply_override(c, "seed=7");
  EXPECT_EQ(c.get_real("t_end"), 0.01);
  EXPECT_EQ(c.get_int("level"), 5);
  EXPECT_EQ(c.get_real("Re"), 1.0);
  EXPECT_EQ(c.get_real("H0_1"), 0.5);
  EXPECT_EQ(c.get_real("tau"), 1e-4);
  EXPECT_FALSE(c.get_bool("gl_normal_force"));
  EXPECT_EQ(c.get_string("surface"), "torus");
  EXPECT_EQ(c.get_string("shape_operator"), "p2_map");
  EXPECT_EQ(c.get_string("mesh_file"), "a b.off");
  EXPECT_EQ(c.get_int("seed"), 7);
  EXPECT_EQ(c.origin("t_end").kind, ConfigOrigin::Kind::command_line);
  EXPECT_EQ(c.origin("t_end").location(), "--set t_end=0.01");
}

TEST(ConfigOverride, IsValidatedLikeAFile) {
  EXPECT_EQ(override_error("epss=0.03"), "--set epss=0.03: unknown key 'epss' (did you mean 'eps'?)");
  EXPECT_EQ(override_error("tend=1"), "--set tend=1: unknown key 'tend' (did you mean 't_end'?)");
  EXPECT_EQ(override_error("eps=abc"),
            "--set eps=abc: key 'eps' expects a real number, got \"abc\"");
  EXPECT_EQ(override_error("eps=-1"), "--set eps=-1: key 'eps' = -1 is out of range: expected > 0");
  EXPECT_EQ(override_error("level=4.5"),
            "--set level=4.5: key 'level' expects an integer, got \"4.5\"");
  EXPECT_EQ(override_error("gl_normal_force=yes"),
            "--set gl_normal_force=yes: key 'gl_normal_force' expects a boolean (true or false), "
            "got \"yes\"");
  EXPECT_EQ(override_error("eps=nan"),
            "--set eps=nan: key 'eps' expects a finite real number, got \"nan\"");
  EXPECT_EQ(override_error("eps="), "--set eps=: key 'eps' expects a real number, got \"\"");
  EXPECT_EQ(override_error("linear_solver=pardiso").rfind(
                "--set linear_solver=pardiso: key 'linear_solver' = \"pardiso\" is not an allowed "
                "value: expected one of ",
                0),
            0u);
  EXPECT_EQ(override_error("eps"), "--set eps: expected key=value (for example --set eps=0.02)");
  EXPECT_EQ(override_error("=1"), "--set =1: expected key=value (for example --set eps=0.02)");
}

TEST(ReadConfig, OverridesWinOverTheFileInOrder) {
  const Config c = read_config(simulation_schema(), config_data("good.toml"),
                               {"level=5", "tau=1e-3", "level=6"});
  EXPECT_EQ(c.get_int("level"), 6);
  EXPECT_EQ(c.origin("level").location(), "--set level=6");
  EXPECT_EQ(c.get_real("tau"), 1e-3);
  EXPECT_EQ(c.get_string("surface"), "ellipsoid");  // from the file
}

TEST(ReadConfig, RunsTheCrossKeyChecks) {
  const std::string torus = error_message(
      [] { read_config(simulation_schema(), config_data("torus_radii.toml"), {}); });
  EXPECT_EQ(torus, "torus_r must be smaller than torus_R: torus_r = 1.5 (" +
                       config_data("torus_radii.toml") + ":3), torus_R = 1 (" +
                       config_data("torus_radii.toml") + ":2)");
  EXPECT_EQ(error_message([] { read_config(simulation_schema(), std::nullopt, {"surface=file"}); }),
            "surface = \"file\" needs a mesh_file: surface = \"file\" (--set surface=file), "
            "mesh_file = \"\" (default)");
  EXPECT_EQ(error_message([] { read_config(simulation_schema(), std::nullopt, {"t_end=600"}); }),
            "t_end must not exceed t_max: t_end = 600 (--set t_end=600), t_max = 500 (default)");
  EXPECT_EQ(error_message([] {
              read_config(simulation_schema(), std::nullopt, {"model=overdamped", "gamma=2"});
            }),
            "gamma has no meaning in the overdamped limit (no inertia, no viscosity, friction 1, "
            "u not a state; give the rescaled sigma~, k~, m~ as sigma, k1, k2, m): gamma = 2 "
            "(--set gamma=2), model = \"overdamped\" (--set model=overdamped)");
  EXPECT_EQ(error_message([] {
              read_config(simulation_schema(), std::nullopt,
                          {"model=overdamped", "initial_rotation=0.5"});
            }).rfind("initial_rotation has no meaning in the overdamped limit", 0),
            0u);
  EXPECT_EQ(error_message([] {
              read_config(simulation_schema(), std::nullopt, {"area_constraint=global"});
            }),
            "area_constraint = \"global\" is a variant of the overdamped limit only (the other "
            "models keep the area by their surface pressure): area_constraint = \"global\" "
            "(--set area_constraint=global), model = \"full\" (default)");
  EXPECT_NO_THROW(read_config(simulation_schema(), std::nullopt,
                              {"model=overdamped", "area_constraint=global"}));
  // Re is unused there, and a resolved config.toml repeats its default: accepted.
  EXPECT_NO_THROW(read_config(simulation_schema(), std::nullopt, {"model=overdamped", "Re=3"}));
  EXPECT_NO_THROW(read_config(simulation_schema(), std::nullopt, {"t_end=0"}));
  EXPECT_NO_THROW(read_config(simulation_schema(), std::nullopt, {"t_end=0.01"}));
}

}  // namespace
}  // namespace vesicle

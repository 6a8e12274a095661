#include "cli/verify_command.hpp"

#include <fmt/core.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "common/observed_order.hpp"
#include "models/laplace_beltrami_problem.hpp"

namespace vesicle::cli {

namespace {

struct VerifyOptions {
  int first_level = 1;
  int last_level = 5;
  int level = -1;  // a single level (e.g. the level-6 reference problem); overrides the range
  bool json = false;
  std::string surface = "both";
  LaplaceBeltramiOptions problem;
};

nlohmann::json phases_json(const LaplaceBeltramiPhases& p) {
  return {{"mesh", p.mesh},         {"geometry", p.geometry}, {"assembly", p.assembly},
          {"solve", p.solve},       {"error", p.error},       {"total", p.total}};
}

nlohmann::json to_json(const std::vector<LaplaceBeltramiResult>& results) {
  nlohmann::json list = nlohmann::json::array();
  std::vector<Real> h, l2, h1;
  for (const auto& r : results) {
    h.push_back(r.h);
    l2.push_back(r.l2_error);
    h1.push_back(r.h1_error);
  }
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    nlohmann::json entry = {{"level", r.level},
                            {"h", r.h},
                            {"dofs", r.dofs},
                            {"l2_error", r.l2_error},
                            {"h1_error", r.h1_error},
                            {"l2_order", nullptr},
                            {"h1_order", nullptr},
                            {"seconds", phases_json(r.seconds)},
                            {"cpu_seconds", phases_json(r.cpu_seconds)}};
    if (i > 0) {
      entry["l2_order"] = observed_orders({h[i - 1], h[i]}, {l2[i - 1], l2[i]})[0];
      entry["h1_order"] = observed_orders({h[i - 1], h[i]}, {h1[i - 1], h1[i]})[0];
    }
    list.push_back(entry);
  }
  return list;
}

void print_table(const std::string& surface, const nlohmann::json& rows) {
  fmt::print("Laplace-Beltrami -Lap_S f + f = g on the {}, P2 on the P2 surface\n", surface);
  fmt::print("wall seconds per phase; cpu s: process CPU seconds of the whole solve\n");
  fmt::print(
      "{:>5} {:>10} {:>9} {:>11} {:>7} {:>11} {:>7} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8}\n",
      "level", "h", "dofs", "L2 error", "order", "H1 error", "order", "mesh s", "geom s",
      "assemb s", "solve s", "error s", "total s", "cpu s");
  for (const auto& r : rows) {
    auto order = [](const nlohmann::json& o) {
      return o.is_null() ? std::string("-") : fmt::format("{:.2f}", o.get<double>());
    };
    const auto& s = r["seconds"];
    fmt::print(
        "{:>5} {:>10.4e} {:>9} {:>11.4e} {:>7} {:>11.4e} {:>7} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f} "
        "{:>8.3f} {:>8.3f} {:>8.3f}\n",
        r["level"].get<int>(), r["h"].get<double>(), r["dofs"].get<Index>(),
        r["l2_error"].get<double>(), order(r["l2_order"]), r["h1_error"].get<double>(),
        order(r["h1_order"]), s["mesh"].get<double>(), s["geometry"].get<double>(),
        s["assembly"].get<double>(), s["solve"].get<double>(), s["error"].get<double>(),
        s["total"].get<double>(), r["cpu_seconds"]["total"].get<double>());
  }
  fmt::print("\n");
}

void run(const VerifyOptions& options) {
  const int first = options.level >= 0 ? options.level : options.first_level;
  const int last = options.level >= 0 ? options.level : options.last_level;
  nlohmann::json out;
  for (auto surface : {LaplaceBeltramiSurface::sphere, LaplaceBeltramiSurface::ellipsoid}) {
    if (options.surface != "both" && options.surface != to_string(surface)) continue;
    out[to_string(surface)] = to_json(laplace_beltrami_study(surface, first, last, options.problem));
    if (!options.json) print_table(to_string(surface), out[to_string(surface)]);
  }
  if (options.json) fmt::print("{}\n", out.dump(2));
}

}  // namespace

void add_verify_command(CLI::App& app) {
  auto options = std::make_shared<VerifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "Laplace-Beltrami convergence study -Lap_S f + f = g with exact f = xyz + x on the unit "
      "sphere and on the ellipsoid (1, 0.8, 0.6): L2 and H1 errors and observed orders");
  cmd->add_option("--first-level", options->first_level, "coarsest icosphere level")
      ->check(CLI::Range(0, 8))
      ->capture_default_str();
  cmd->add_option("--last-level", options->last_level, "finest icosphere level")
      ->check(CLI::Range(0, 8))
      ->capture_default_str();
  cmd->add_option("--level", options->level,
                  "solve on this one level only (e.g. 6: the 163,842-DoF reference problem)")
      ->check(CLI::Range(0, 8));
  cmd->add_option("--quadrature-degree", options->problem.quadrature_degree,
                  "exactness degree of the triangle quadrature rule")
      ->capture_default_str();
  cmd->add_option("--solver", options->problem.solver, "linear solver (make_linear_solver name): cholmod, umfpack, mumps, sparselu")
      ->capture_default_str();
  cmd->add_option("--surface", options->surface, "sphere, ellipsoid or both")
      ->check(CLI::IsMember({"sphere", "ellipsoid", "both"}))
      ->capture_default_str();
  cmd->add_flag("--json", options->json, "print one JSON object keyed by surface");
  cmd->callback([options] {
    if (options->level < 0 && options->first_level > options->last_level) {
      throw CLI::ValidationError("--first-level", "must not exceed --last-level");
    }
    run(*options);
  });
}

}  // namespace vesicle::cli

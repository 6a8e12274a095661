#pragma once
// What a run writes to its output folder: diagnostics.csv (one row per step, streamed), and a
// VTU per output step collected in fields.pvd (ParaView).
#include <filesystem>
#include <memory>

#include "io/csv_writer.hpp"
#include "io/pvd_writer.hpp"
#include "time/simulation.hpp"

namespace vesicle {

class SimulationOutput {
 public:
  /// Creates `directory` if needed and starts diagnostics.csv and fields.pvd there.
  /// output_interval: write fields every that many steps (and at step 0); 0 = never.
  SimulationOutput(std::filesystem::path directory, int output_interval);
  /// Continues the output of a run restarted at the simulation's current step: keeps the rows
  /// and snapshots up to that step and drops what a killed run wrote after it.
  static SimulationOutput resume(std::filesystem::path directory, int output_interval,
                                 const Simulation& simulation);

  /// Appends the diagnostics row of the simulation's current step and, on output steps
  /// (every output_interval steps, and step 0), its fields.
  void record(const Simulation& simulation);
  /// Writes the fields of the current step unless they were already written (the final step).
  void record_fields_if_missing(const Simulation& simulation);

  const std::filesystem::path& directory() const { return directory_; }
  Index vtu_count() const { return static_cast<Index>(pvd_.entries().size()); }

 private:
  SimulationOutput(std::filesystem::path directory, int output_interval, CsvWriter diagnostics,
                   PvdWriter pvd);
  void write_fields(const Simulation& simulation);

  std::filesystem::path directory_;
  int output_interval_;
  CsvWriter diagnostics_;
  PvdWriter pvd_;
  Index last_field_step_ = -1;
};

/// The unit normal and the Gaussian curvature at each P2 node, averaged over the elements
/// around it (what the VTU files show as nu and K).
struct NodalCurvature {
  Points nu;  ///< n_p2_nodes x 3, outward
  VecX K;     ///< n_p2_nodes
};
NodalCurvature nodal_normal_and_gaussian_curvature(const Simulation& simulation);

/// Writes the fields of the simulation's current state to a .vtu file: phi, mu, u, P u (the
/// tangential velocity), |P u|, u.nu, p (P1, interpolated to the edge nodes), H, K and the
/// normal nu (K and nu averaged at each node over its elements).
void write_simulation_vtu(const std::filesystem::path& path, const Simulation& simulation);

}  // namespace vesicle

#pragma once
#include <CLI/CLI.hpp>

namespace vesicle::cli {

/// `vesicle render DIR [--steps first,last|all|N,M,...] [--output DIR] [--width W] [--height H]
/// [--elevation deg] [--azimuth deg] [--pu-max value]`: PNG snapshots of the surface of the
/// chosen output steps of a run (fields.pvd and its VTU files), coloured by phi
/// (phi_NNNNNN.png) and by |P u| (abs_Pu_NNNNNN.png), by tools/python/render_surface.py
/// (python3-vtk9 reads the VTU, matplotlib's Agg backend draws it headless). Every image of one
/// call has the same camera, axis limits and colour range. A missing file or step is a one-line
/// vesicle::Error.
void add_render_command(CLI::App& app);

}  // namespace vesicle::cli

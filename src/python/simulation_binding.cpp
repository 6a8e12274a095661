// vesicle.Simulation: a run of `vesicle run` driven from Python (time/simulation_run.hpp).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "io/config/config_reader.hpp"
#include "python/bindings.hpp"
#include "time/simulation_keys.hpp"
#include "time/simulation_run.hpp"

namespace py = pybind11;

namespace vesicle::python {

namespace {

// A keyword argument as the `key=value` text of `vesicle run --set`, so the program's reader
// checks its type, range and spelling with the program's messages.
std::string assignment(const std::string& key, const py::handle& value) {
  std::string text;
  if (py::isinstance<py::bool_>(value)) {
    text = value.cast<bool>() ? "true" : "false";
  } else if (py::isinstance<py::int_>(value)) {
    text = py::str(value).cast<std::string>();
  } else if (py::isinstance<py::float_>(value)) {
    text = py::repr(value).cast<std::string>();  // shortest text that reads back exactly
  } else if (py::isinstance<py::str>(value)) {
    const std::string s = value.cast<std::string>();
    const char quote = s.find('"') == std::string::npos ? '"' : '\'';
    text = quote + s + quote;
  } else {
    VESICLE_THROW("key '" << key << "' must be a number, a bool or a str, got "
                          << py::str(py::type::of(value).attr("__name__")).cast<std::string>());
  }
  return key + "=" + text;
}

std::vector<std::string> assignments(const py::kwargs& keys) {
  std::vector<std::string> out;
  for (const auto& [key, value] : keys) out.push_back(assignment(key.cast<std::string>(), value));
  return out;
}

void warn(const std::string& text) {
  py::module_::import("warnings").attr("warn")(text, py::arg("stacklevel") = 2);
}

std::optional<SurfaceMeshData> surface_of(const std::optional<Mesh>& mesh) {
  if (!mesh) return std::nullopt;
  return mesh->data;
}

// A run plus what Python reads of it. Arrays of the state are copies made once per step at
// first access: Simulation swaps its vectors every step, so a view would dangle.
class PySimulation {
 public:
  explicit PySimulation(std::unique_ptr<SimulationRun> run)
      : run_(std::move(run)), triangles_(p2_triangles(run_->simulation().surface().mesh())) {}

  SimulationRun& run() { return *run_; }
  const Simulation& simulation() const { return run_->simulation(); }

  std::optional<std::string> step() {
    const std::optional<StopReason> reason = run_->step();
    state_ = py::none();
    if (!reason) return std::nullopt;
    return to_string(*reason);
  }

  std::string run_until(std::optional<Real> until, const py::object& callback, py::object self) {
    if (until) {
      VESICLE_CHECK(*until > 0, "run(until=" << *until << "): until must be > 0");
      run_->set_end_time(*until);
    }
    std::atomic<bool> stop{false};
    std::exception_ptr python_error;  // a KeyboardInterrupt or the callback's exception
    RunHooks hooks;
    hooks.interrupt = &stop;
    hooks.on_step = [&](const Simulation&) {
      state_ = py::none();
      if (stop.load()) return;
      try {
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        if (!callback.is_none() && callback(self).is(py::bool_(false))) stop.store(true);
      } catch (py::error_already_set&) {
        python_error = std::current_exception();
        stop.store(true);
      }
    };
    hooks.on_notice = [](const std::string& text) { warn(text); };
    const RunResult& result = run_->run(hooks);
    state_ = py::none();
    if (python_error) std::rethrow_exception(python_error);
    return to_string(result.reason);
  }

  py::dict diagnostics() const {
    py::dict d;
    const std::vector<std::string> columns = StepDiagnostics::columns();
    const std::vector<double> values = simulation().diagnostics().values();
    for (std::size_t i = 0; i < columns.size(); ++i) d[py::str(columns[i])] = values[i];
    return d;
  }

  py::object fields() { return state()["fields"]; }
  py::object nodes() { return state()["nodes"]; }
  py::object triangles() const { return triangles_; }

 private:
  py::dict state() {
    if (state_.is_none()) {
      const Simulation& s = simulation();
      const SurfaceFields& f = s.fields();
      py::dict fields;
      fields["phi"] = vector_array(f.phi);
      fields["mu"] = vector_array(f.mu);
      fields["u"] = read_only_points(to_points(f.u));
      fields["p"] = vector_array(f.p);
      fields["H"] = vector_array(f.H);
      fields["K"] = vector_array(nodal_normal_and_gaussian_curvature(s).K);
      py::dict state;
      state["fields"] = fields;
      state["nodes"] = read_only_points(s.surface().geometry().nodes());
      state_ = state;
    }
    return state_.cast<py::dict>();
  }

  static py::object vector_array(const VecX& v) {
    py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.data(), v.data() + v.size(), a.mutable_data());
    a.attr("flags").attr("writeable") = false;
    return a;
  }

  std::unique_ptr<SimulationRun> run_;
  py::object triangles_;
  py::object state_ = py::none();  // the arrays of the current step, made at first access
};

std::unique_ptr<PySimulation> make_simulation(const std::optional<std::filesystem::path>& config,
                                              const std::optional<std::filesystem::path>& output,
                                              bool overwrite, const std::optional<Mesh>& mesh,
                                              const py::kwargs& keys) {
  Config resolved = read_config(simulation_schema(), config, assignments(keys));
  return std::make_unique<PySimulation>(SimulationRun::start(
      std::move(resolved), surface_of(mesh), output.value_or(std::filesystem::path()), overwrite,
      warn));
}

std::unique_ptr<PySimulation> restart_simulation(const std::filesystem::path& directory,
                                                 const std::optional<Mesh>& mesh,
                                                 const py::kwargs& keys) {
  return std::make_unique<PySimulation>(
      SimulationRun::restart(directory, assignments(keys), surface_of(mesh), warn));
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<PySimulation>(m, "Simulation", R"(A simulation as `vesicle run` makes it.

Simulation(config=None, output=None, overwrite=False, mesh=None, **keys): the configuration is
the declared defaults, then the TOML file `config`, then `keys` (the keys of
`vesicle config --list`, with the same types, ranges and messages: a bad or misspelled key
raises vesicle.Error naming it). With `output`, the run writes to that folder what
`vesicle run --output` writes (config.toml, diagnostics.csv, fields.pvd and the VTU files,
checkpoints/, summary.json at each stop of run()). `mesh` (a vesicle.Mesh) replaces the surface
the keys describe. The simulation is initialized (step 0) on construction.)")
      .def(py::init(&make_simulation), py::kw_only(), py::arg("config") = py::none(),
           py::arg("output") = py::none(), py::arg("overwrite") = false,
           py::arg("mesh") = py::none())
      .def_static("restart", &restart_simulation, py::arg("directory"), py::kw_only(),
                  py::arg("mesh") = py::none(),
                  R"(Continues the run in `directory` from its newest valid checkpoint, as
`vesicle run --restart DIRECTORY`; keyword arguments may change the stopping and output keys
(t_end, max_steps, ...). `mesh`: the run's surface if it came from a vesicle.Mesh.)")
      .def("step", &PySimulation::step,
           R"(One time step as run() takes it (retries of failed steps, output, checkpoints).
Returns the stop reason that now holds ('critical_time', 'equilibrium') or None. Raises
vesicle.Error if the run has stopped already ('end_time', 'max_steps') or the step failed.)")
      .def(
          "run",
          [](py::object self, std::optional<Real> until, py::object callback) {
            return self.cast<PySimulation&>().run_until(until, callback, self);
          },
          py::arg("until") = py::none(), py::arg("callback") = py::none(),
          R"(Runs until a stopping rule fires and returns its name: 'end_time' (t reached
`until`, default the key t_end), 'max_steps', 'critical_time', 'equilibrium' or 'interrupted'
(Ctrl-C, re-raised as KeyboardInterrupt after the results are written, or `callback` returned
False). callback(sim) is called after every step. A failure raises vesicle.Error after the
results and a checkpoint of the last good step are written. Can be called again to go on.)")
      .def_property_readonly("time", [](const PySimulation& s) { return s.simulation().time(); })
      .def_property_readonly("step_count",
                             [](const PySimulation& s) { return s.simulation().step_count(); })
      .def_property_readonly("diagnostics", &PySimulation::diagnostics,
                             "the diagnostics.csv row of the current step, as a dict")
      .def_property_readonly(
          "fields", &PySimulation::fields,
          "dict of read-only arrays of the current step: phi, mu, H, K (one value per P2 node), "
          "u (n x 3), p (one value per vertex)")
      .def_property_readonly("nodes", &PySimulation::nodes,
                             "P2 node positions of the current surface, n x 3 (read-only)")
      .def_property_readonly("triangles", &PySimulation::triangles,
                             "P2 node indices of each triangle, m x 6 (read-only)")
      .def_property_readonly(
          "output",
          [](PySimulation& s) -> std::optional<std::filesystem::path> {
            if (s.run().directory().empty()) return std::nullopt;
            return s.run().directory();
          },
          "the output folder, or None")
      .def("write_vtu", [](const PySimulation& s, const std::filesystem::path& path) {
        write_simulation_vtu(path, s.simulation());
      }, py::arg("path"), "writes the current state as one .vtu file, as the run's snapshots");
}

}  // namespace vesicle::python

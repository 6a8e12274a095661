"""A run made from Python equals `vesicle run`'s bitwise, and so do restarts.

tests/cli/compare_runs.py compares two run folders: every diagnostics.csv column but the wall
times (*_s), fields.pvd and every VTU byte for byte."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import vesicle

KEYS = dict(level=1, max_steps=4, pre_relax_steps=5, output_interval=1, checkpoint_interval=2,
            initial_phase="phi1", Re=1.5)


def cli_run(program, folder, keys, *extra):
    args = [program, "run", "--output", str(folder), "--quiet"]
    for key, value in keys.items():
        args += ["--set", f"{key}={value}"]
    subprocess.run(args + list(extra), check=True)


def compare(source_dir, a, b):
    script = os.path.join(source_dir, "tests", "cli", "compare_runs.py")
    result = subprocess.run([sys.executable, script, str(a), str(b)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr + result.stdout


def summary(folder):
    s = json.load(open(os.path.join(folder, "summary.json")))
    return {k: v for k, v in s.items() if not k.startswith("wall_s")}


def last_vtu_point_data(folder, name):
    files = sorted(f for f in os.listdir(folder) if f.endswith(".vtu"))
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(folder, files[-1]))
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetPointData().GetArray(name))


def test_python_run_equals_cli_run(program, source_dir, tmp_path):
    cli_run(program, tmp_path / "cli", KEYS)
    sim = vesicle.Simulation(output=str(tmp_path / "python"), **KEYS)
    assert sim.run() == "max_steps"
    compare(source_dir, tmp_path / "cli", tmp_path / "python")
    assert summary(tmp_path / "cli") == summary(tmp_path / "python")
    # The arrays are the final state the files hold, bitwise.
    for name in ("phi", "mu", "H", "K"):
        assert np.array_equal(sim.fields[name], last_vtu_point_data(tmp_path / "cli", name)), name
    assert np.array_equal(sim.fields["u"], last_vtu_point_data(tmp_path / "cli", "u"))


def test_step_by_step_equals_run(source_dir, tmp_path):
    vesicle.Simulation(output=str(tmp_path / "run"), **KEYS).run()
    sim = vesicle.Simulation(output=str(tmp_path / "steps"), **KEYS)
    while True:
        try:
            sim.step()
        except vesicle.Error as e:
            assert "max_steps" in str(e)
            break
    sim.run()  # the stop: final snapshot, checkpoint and summary, no further step
    compare(source_dir, tmp_path / "run", tmp_path / "steps")


def test_python_restart_equals_cli_restart_and_full_run(program, source_dir, tmp_path):
    cli_run(program, tmp_path / "full", KEYS)
    half = dict(KEYS, max_steps=2)
    cli_run(program, tmp_path / "cli_half", half)
    vesicle.Simulation(output=str(tmp_path / "py_half"), **half).run()
    subprocess.run([program, "run", "--restart", str(tmp_path / "cli_half"), "--set",
                    "max_steps=4", "--quiet"], check=True)
    sim = vesicle.Simulation.restart(str(tmp_path / "py_half"), max_steps=4)
    assert sim.step_count == 2
    assert sim.run() == "max_steps"
    compare(source_dir, tmp_path / "full", tmp_path / "cli_half")
    compare(source_dir, tmp_path / "full", tmp_path / "py_half")
    assert summary(tmp_path / "cli_half") == summary(tmp_path / "py_half")


def test_restart_refuses_a_physics_key(tmp_path):
    vesicle.Simulation(output=str(tmp_path / "run"), **KEYS).run()
    with pytest.raises(vesicle.Error, match=r"'eps' is 0\.02 in the checkpoint and cannot change"):
        vesicle.Simulation.restart(str(tmp_path / "run"), eps=0.1)


def test_continuing_in_process_equals_a_cli_restart(program, source_dir, tmp_path):
    # Stopped at step 2, between the checkpoints of every 3 steps: going on in the same process
    # starts the solvers afresh, as `vesicle run --restart` does.
    keys = dict(KEYS, max_steps=0, t_end=0.002, checkpoint_interval=3)
    cli_run(program, tmp_path / "cli", keys)
    subprocess.run([program, "run", "--restart", str(tmp_path / "cli"), "--set", "t_end=0.004",
                    "--quiet"], check=True)
    sim = vesicle.Simulation(output=str(tmp_path / "python"), **keys)
    assert sim.run() == "end_time" and sim.step_count == 2
    assert sim.run(until=0.004) == "end_time" and sim.step_count == 4
    compare(source_dir, tmp_path / "cli", tmp_path / "python")

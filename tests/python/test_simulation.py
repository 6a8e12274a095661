"""vesicle.Simulation: stepping, stop reasons and the arrays of the state."""
import csv

import numpy as np
import pytest

import vesicle
from conftest import TINY


def test_run_stops_at_max_steps_and_step_refuses_to_go_on():
    sim = vesicle.Simulation(**TINY)
    assert sim.step_count == 0 and sim.time == 0
    assert sim.run() == "max_steps"
    assert sim.step_count == 3
    assert sim.time == pytest.approx(3e-3, rel=1e-12)
    with pytest.raises(vesicle.Error, match=r"the run has stopped \(max_steps"):
        sim.step()


def test_until_is_the_end_time_and_callback_sees_every_step():
    sim = vesicle.Simulation(level=1, pre_relax_steps=5, tau=1e-3)
    seen = []
    assert sim.run(until=2.5e-3, callback=lambda s: seen.append(s.step_count)) == "end_time"
    assert seen == [1, 2, 3]
    assert sim.time == pytest.approx(2.5e-3, rel=1e-12)  # the last step is shortened
    assert sim.diagnostics["tau"] == pytest.approx(0.5e-3, rel=1e-9)


def test_callback_returning_false_interrupts():
    sim = vesicle.Simulation(level=1, pre_relax_steps=5)
    assert sim.run(callback=lambda s: s.step_count < 2) == "interrupted"
    assert sim.step_count == 2


def test_callback_exception_propagates_after_the_step():
    sim = vesicle.Simulation(level=1, pre_relax_steps=5)

    def fail(s):
        raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError, match="from the callback"):
        sim.run(callback=fail)
    assert sim.step_count == 1


def test_step_returns_none_while_the_run_goes_on():
    sim = vesicle.Simulation(**TINY)
    assert sim.step() is None
    assert sim.step_count == 1


def test_arrays_have_the_shapes_of_the_mesh_and_are_read_only():
    sim = vesicle.Simulation(**TINY)
    n = sim.nodes.shape[0]
    assert sim.nodes.shape == (162, 3) and sim.triangles.shape == (80, 6)
    assert sim.triangles.max() == n - 1
    f = sim.fields
    assert set(f) == {"phi", "mu", "u", "p", "H", "K"}
    for name in ("phi", "mu", "H", "K"):
        assert f[name].shape == (n,)
    assert f["u"].shape == (n, 3) and f["p"].shape == (42,)
    with pytest.raises(ValueError):
        f["phi"][0] = 1
    assert np.allclose(np.linalg.norm(sim.nodes, axis=1), 1.0, atol=0.05)
    # phi0 = tanh(100 x): the sign of phi follows x.
    x = sim.nodes[:, 0]
    assert np.all(np.sign(f["phi"][np.abs(x) > 0.1]) == np.sign(x[np.abs(x) > 0.1]))
    # The arrays of one step are the same objects; a step makes new ones, the old stay valid.
    assert sim.fields["phi"] is f["phi"]
    old = f["phi"].copy()
    sim.step()
    assert sim.fields["phi"] is not f["phi"]
    assert np.array_equal(f["phi"], old)


def test_diagnostics_has_exactly_the_csv_columns(tmp_path):
    sim = vesicle.Simulation(output=str(tmp_path / "run"), **TINY)
    sim.run()
    with open(tmp_path / "run" / "diagnostics.csv") as f:
        rows = list(csv.reader(f))
    assert list(sim.diagnostics) == rows[0]
    assert [float(x) for x in rows[-1] if x] and sim.diagnostics["step"] == 3
    for name, text in zip(rows[0], rows[-1]):
        if not name.endswith("_s"):
            assert sim.diagnostics[name] == float(text), name


def test_output_folder_is_not_overwritten_by_default(tmp_path):
    vesicle.Simulation(output=str(tmp_path / "run"), **TINY).run()
    with pytest.raises(vesicle.Error, match=r"already holds a run .*--overwrite"):
        vesicle.Simulation(output=str(tmp_path / "run"), **TINY)
    vesicle.Simulation(output=str(tmp_path / "run"), overwrite=True, **TINY)


def test_the_programs_notes_arrive_as_warnings():
    with pytest.warns(UserWarning, match=r"^note: the P2 node spacing .* under-resolved"):
        vesicle.Simulation(level=1, pre_relax_steps=0)

"""vesicle.Mesh: a surface from arrays, with the checks of the mesh readers."""
import numpy as np
import pytest

import vesicle


def icosphere_arrays():
    """The vertices and vertex triangles of the level-1 icosphere, from a Simulation."""
    sim = vesicle.Simulation(level=1, pre_relax_steps=0)
    n_vertices = int(sim.triangles[:, :3].max()) + 1
    return np.array(sim.nodes[:n_vertices]), np.array(sim.triangles[:, :3])


def test_round_trip_of_the_arrays():
    vertices, triangles = icosphere_arrays()
    mesh = vesicle.Mesh(vertices, triangles)
    assert mesh.n_vertices == 42
    assert np.array_equal(mesh.nodes[:42], vertices)
    assert np.array_equal(mesh.triangles[:, :3], triangles)
    # Linear input: each edge node is the midpoint of its edge.
    t = mesh.triangles
    assert np.array_equal(mesh.nodes[t[:, 3]], 0.5 * (mesh.nodes[t[:, 0]] + mesh.nodes[t[:, 1]]))


def test_simulation_on_a_mesh_from_arrays():
    vertices, triangles = icosphere_arrays()
    sim = vesicle.Simulation(mesh=vesicle.Mesh(1.2 * vertices, triangles), pre_relax_steps=5,
                             max_steps=2)
    assert sim.run() == "max_steps"
    assert sim.triangles.shape == (80, 6)
    assert np.abs(sim.nodes).max() == pytest.approx(1.2, rel=0.05)


def test_open_surface_is_rejected_naming_the_edge():
    vertices, triangles = icosphere_arrays()
    with pytest.raises(vesicle.Error, match=r"vesicle\.Mesh: .*not closed.*numbered from 0 in array order"):
        vesicle.Mesh(vertices, triangles[1:])


def test_inconsistent_orientation_is_rejected():
    vertices, triangles = icosphere_arrays()
    flipped = triangles.copy()
    flipped[0] = flipped[0, ::-1]
    with pytest.raises(vesicle.Error, match=r"vesicle\.Mesh: .*orient"):
        vesicle.Mesh(vertices, flipped)


def test_bad_shapes_and_indices():
    vertices, triangles = icosphere_arrays()
    with pytest.raises(vesicle.Error, match=r"vertices must be an n x 3 array"):
        vesicle.Mesh(vertices[:, :2], triangles)
    with pytest.raises(vesicle.Error, match=r"triangles must hold integers"):
        vesicle.Mesh(vertices, triangles.astype(float))
    bad = triangles.copy()
    bad[5, 1] = 42
    with pytest.raises(vesicle.Error, match=r"triangle 5 has node index 42, expected 0 to 41"):
        vesicle.Mesh(vertices, bad)


def test_six_node_triangles_keep_their_edge_nodes():
    sim = vesicle.Simulation(level=1, pre_relax_steps=0)
    nodes, triangles = np.array(sim.nodes), np.array(sim.triangles)
    mesh = vesicle.Mesh(nodes, triangles)
    assert np.array_equal(mesh.nodes, nodes)  # the icosphere's curved edge nodes, not midpoints
    assert np.array_equal(mesh.triangles, triangles)
    # The same surface with its nodes in another order reads back to the same positions.
    order = np.random.default_rng(1).permutation(len(nodes))
    inverse = np.argsort(order)
    shuffled = vesicle.Mesh(nodes[order], inverse[triangles])
    assert np.array_equal(shuffled.nodes[shuffled.triangles], nodes[triangles])
    run = vesicle.Simulation(mesh=mesh, pre_relax_steps=5, max_steps=1)
    assert run.run() == "max_steps"


def test_six_node_triangles_that_disagree_on_an_edge_node_are_rejected():
    sim = vesicle.Simulation(level=1, pre_relax_steps=0)
    nodes, triangles = np.array(sim.nodes), np.array(sim.triangles)
    bad = triangles.copy()
    bad[0, 3] = bad[1, 4] if bad[1, 4] != bad[0, 3] else bad[1, 5]
    with pytest.raises(vesicle.Error, match=r"vesicle\.Mesh: .*(edge node|inconsistent edge nodes).*triangle"):
        vesicle.Mesh(nodes, bad)
    corner_as_edge = triangles.copy()
    corner_as_edge[0, 3] = triangles[1, 0]
    with pytest.raises(vesicle.Error, match=r"vesicle\.Mesh: node \d+ is .* of triangle \d+ but"):
        vesicle.Mesh(nodes, corner_as_edge)


def test_a_run_on_arrays_restarts_with_its_mesh(tmp_path):
    vertices, triangles = icosphere_arrays()
    mesh = vesicle.Mesh(vertices, triangles)
    keys = dict(pre_relax_steps=5, max_steps=2, checkpoint_interval=1)
    vesicle.Simulation(mesh=mesh, output=str(tmp_path / "run"), **keys).run()
    sim = vesicle.Simulation.restart(str(tmp_path / "run"), mesh=mesh, max_steps=3)
    assert sim.step_count == 2 and sim.run() == "max_steps" and sim.step_count == 3
    # Without it, the surface keys (an icosphere of level 4) make another mesh.
    with pytest.raises(vesicle.Error, match=r"was written on another mesh"):
        vesicle.Simulation.restart(str(tmp_path / "run"), max_steps=4)

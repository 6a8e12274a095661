"""vesicle.Simulation's keys: the program's declarations, ranges and messages."""
import subprocess

import pytest

import vesicle
from conftest import TINY


def test_misspelled_key_is_named_with_the_suggestion():
    with pytest.raises(vesicle.Error, match=r"unknown key 'epss' \(did you mean 'eps'\?\)"):
        vesicle.Simulation(epss=0.02)


def test_out_of_range_value_names_the_key_and_range():
    with pytest.raises(vesicle.Error, match=r"key 'eps' = -1 is out of range: expected > 0"):
        vesicle.Simulation(eps=-1)


def test_wrong_type_names_the_key():
    with pytest.raises(vesicle.Error, match=r"key 'level' expects an integer"):
        vesicle.Simulation(level=1.5)
    with pytest.raises(vesicle.Error, match=r"key 'Re' must be a number, a bool or a str, got list"):
        vesicle.Simulation(Re=[1, 2])


def test_cross_key_check_runs():
    with pytest.raises(vesicle.Error, match=r"t_end must not exceed t_max"):
        vesicle.Simulation(t_end=600)


def test_error_message_is_the_programs(program):
    cli = subprocess.run([program, "config", "--check", "/dev/null", "--set", "epss=1"],
                         capture_output=True, text=True)
    with pytest.raises(vesicle.Error) as python:
        vesicle.Simulation(epss=1)
    assert cli.stderr.strip() == "vesicle: error: " + str(python.value)


def test_config_file_then_keyword_overrides(tmp_path):
    config = tmp_path / "run.toml"
    config.write_text("level = 1\nRe = 1\npre_relax_steps = 5\n")
    sim = vesicle.Simulation(config=str(config), Re=0.5, max_steps=1)
    assert sim.triangles.shape == (80, 6)
    bad = tmp_path / "bad.toml"
    bad.write_text("level = 1\ntend = 1\n")
    with pytest.raises(vesicle.Error, match=r"bad\.toml:2: unknown key 'tend' \(did you mean 't_end'\?\)"):
        vesicle.Simulation(config=str(bad))


def test_version_is_the_programs(program):
    out = subprocess.run([program, "--version"], capture_output=True, text=True, check=True)
    assert vesicle.__version__ in out.stdout.split()

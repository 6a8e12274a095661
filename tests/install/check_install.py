#!/usr/bin/python3
"""Installs vesicle into a temporary prefix and runs the installed program and module there.

Usage: check_install.py CMAKE BUILD_DIR SOURCE_DIR PYTHON_INSTALL_DIR

`cmake --install BUILD_DIR --prefix TMP` must give TMP/bin/vesicle with its plotting scripts in
TMP/share/vesicle/python, the module in TMP/PYTHON_INSTALL_DIR and the documentation in
TMP/share/doc/vesicle; the installed program
and module must run (a tiny simulation each) from there, away from the build tree, and report
one version, the one of CITATION.cff and of CHANGELOG.md's newest entry.
"""
import json
import os
import re
import subprocess
import sys
import tempfile


def main():
    cmake, build, source, python_dir = sys.argv[1:5]
    with tempfile.TemporaryDirectory() as prefix:
        subprocess.run([cmake, "--install", build, "--prefix", prefix], check=True,
                       stdout=subprocess.DEVNULL)
        program = os.path.join(prefix, "bin", "vesicle")
        docs = os.path.join(prefix, "share", "doc", "vesicle")
        for name in ("README.md", "LICENSE", "CHANGELOG.md", "CITATION.cff",
                     os.path.join("docs", "python.md"),
                     os.path.join("examples", "python", "01_default_run_energies.py")):
            assert os.path.isfile(os.path.join(docs, name)), f"not installed: {name}"

        version = subprocess.run([program, "--version"], capture_output=True, text=True,
                                 check=True).stdout.strip()
        run = os.path.join(prefix, "run")
        subprocess.run([program, "run", "--output", run, "--quiet", "--set", "level=1",
                        "--set", "max_steps=2", "--set", "pre_relax_steps=5"], check=True,
                       cwd=prefix)
        assert json.load(open(os.path.join(run, "summary.json")))["version"] == version
        # plot runs the scripts installed beside the program.
        assert os.path.isfile(os.path.join(prefix, "share", "vesicle", "python",
                                           "plot_diagnostics.py"))
        subprocess.run([program, "plot", run], check=True, cwd=prefix, stdout=subprocess.DEVNULL)
        assert os.path.isfile(os.path.join(run, "energies.png"))

        env = dict(os.environ, PYTHONPATH=os.path.join(prefix, python_dir))
        script = ("import vesicle; s = vesicle.Simulation(level=1, max_steps=2, "
                  "pre_relax_steps=5); print(s.run(), vesicle.__version__, vesicle.__file__)")
        out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                             check=True, env=env, cwd=prefix).stdout.split()
        assert out[0] == "max_steps" and out[1] == version, out
        assert out[2].startswith(prefix), f"the module came from {out[2]}, not the prefix"

    citation = open(os.path.join(source, "CITATION.cff")).read()
    assert re.search(rf'^version: "{re.escape(version)}"$', citation, re.M), "CITATION.cff version"
    changelog = open(os.path.join(source, "CHANGELOG.md")).read()
    newest = re.search(r"^## (\S+)", changelog, re.M).group(1)
    assert newest == version, f"CHANGELOG.md's newest entry is {newest}, the version {version}"
    print(f"installed and ran vesicle {version} from a temporary prefix")


main()

#!/usr/bin/python3
"""A convergence study killed with SIGKILL during its reference run continues from the reference's
last checkpoint (`vesicle convergence --restart DIR`) to the same errors as an uninterrupted study.

Usage: kill_study_and_restart.py VESICLE WORK_DIR

1. An uninterrupted tiny study (levels 0, 1 against 2: 64 reference steps, a checkpoint every 4).
2. The same study killed once its progress file of reference step 16 exists; it has no results.
3. `--restart`: convergence.csv, convergence_orders.csv and convergence_history.csv equal the
   uninterrupted study's bitwise, convergence_runs.csv too except the wall times.
4. A damaged newest progress file is reported and the older checkpoint used (same results).
"""
import csv
import filecmp
import os
import shutil
import signal
import subprocess
import sys

from signal_run import signal_when_exists

vesicle, work = sys.argv[1:3]
study = ["convergence", "--levels", "0-1", "--reference-level", "2", "--t-end", "0.002",
         "--set", "eps=0.3", "--set", "beta=4", "--checkpoint-interval", "4"]


def fail(message):
    sys.exit(f"kill_study_and_restart.py: {message}")


def same_results(reference, folder):
    for name in ("convergence.csv", "convergence_orders.csv", "convergence_history.csv"):
        if not filecmp.cmp(os.path.join(reference, name), os.path.join(folder, name), shallow=False):
            fail(f"{folder}/{name} differs from {reference}/{name}")
    rows = [list(csv.DictReader(open(os.path.join(f, "convergence_runs.csv"))))
            for f in (reference, folder)]
    for a, b in zip(*rows):
        a.pop("wall_s"), b.pop("wall_s")
        if a != b:
            fail(f"{folder}/convergence_runs.csv: {b} differs from {a}")


def restart(folder):
    p = subprocess.run([vesicle, "convergence", "--restart", folder], capture_output=True,
                       text=True)
    if p.returncode != 0:
        fail(f"restart of {folder} failed (exit {p.returncode}): {p.stderr}")
    return p.stdout


reference = os.path.join(work, "study_reference")
p = subprocess.run([vesicle, *study, "--output", reference, "--overwrite"], capture_output=True,
                   text=True)
if p.returncode != 0:
    fail(f"the uninterrupted study failed: {p.stderr}")

killed = os.path.join(work, "study_victim")
shutil.rmtree(killed, ignore_errors=True)
signal_when_exists([vesicle, *study, "--output", killed],
                   os.path.join(killed, "checkpoints", "study_000016.vrec"), signal.SIGKILL)
if os.path.exists(os.path.join(killed, "convergence.csv")):
    fail("the killed study wrote results")
damaged = os.path.join(work, "study_damaged")
shutil.rmtree(damaged, ignore_errors=True)
shutil.copytree(killed, damaged)

out = restart(killed)
if "reference level 2: continuing at step" not in out:
    fail(f"the restart did not continue the reference: {out}")
same_results(reference, killed)

# The newest progress file truncated: the study falls back to the older checkpoint.
folder = os.path.join(damaged, "checkpoints")
newest = sorted(n for n in os.listdir(folder) if n.startswith("study_"))[-1]
with open(os.path.join(folder, newest), "r+b") as f:
    f.truncate(40)
out = restart(damaged)
if "trying an older checkpoint" not in out:
    fail(f"a damaged progress file was not reported: {out}")
same_results(reference, damaged)
print("the killed study continued from its checkpoint to the uninterrupted study's errors")

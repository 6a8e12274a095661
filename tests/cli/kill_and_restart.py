#!/usr/bin/python3
"""A run killed with SIGKILL leaves only results a reader can trust, and continues from its
last checkpoint to the same results as an uninterrupted run.

Usage: kill_and_restart.py VESICLE WORK_DIR

1. A reference run of 12 steps (level 2, a snapshot every step, a checkpoint every 2 steps).
2. Runs killed with SIGKILL at different moments (during steps and during output).
   After each kill: every file named like a result is complete -- fields.pvd parses and lists
   only snapshots that VTK reads completely, summary.json is absent or valid JSON, every
   checkpoint reads back (vesicle checks its checksum on restart) -- and diagnostics.csv has only
   complete rows (except possibly a last line without its newline, which readers drop).
3. The last killed run is restarted with `vesicle run --restart` and must equal the reference
   bitwise (compare_runs.py).
4. SIGINT stops after the current step with a checkpoint of it, summary.json and exit 130;
   restarted and killed again, the run has no summary.json (the first stop's is removed).
5. A damaged newest checkpoint is reported and the older one used; with both damaged the
   restart fails with a one-line error naming the folder.
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

from signal_run import signal_when_exists

vesicle, work = sys.argv[1:3]
here = os.path.dirname(os.path.abspath(__file__))
settings = ["--set", "level=2", "--set", "max_steps=12", "--set", "output_interval=1",
            "--set", "checkpoint_interval=2", "--quiet"]
errors = vtkStringOutputWindow()
vtkOutputWindow.SetInstance(errors)


def fail(message):
    sys.exit(f"kill_and_restart.py: {message}")


def run(folder, extra=(), expect=0):
    p = subprocess.run([vesicle, "run", "--output", folder, "--overwrite", *settings, *extra],
                       capture_output=True, text=True)
    if p.returncode != expect:
        fail(f"exit {p.returncode} (expected {expect}): {p.stderr}")
    return p


def check_readable(folder):
    pvd = os.path.join(folder, "fields.pvd")
    if os.path.exists(pvd):
        for entry in ElementTree.parse(pvd).getroot().iter("DataSet"):
            path = os.path.join(folder, entry.get("file"))
            reader = vtkXMLUnstructuredGridReader()
            reader.SetFileName(path)
            reader.Update()
            if errors.GetOutput() or reader.GetOutput().GetNumberOfCells() != 320:
                fail(f"{path} listed in fields.pvd is not a complete snapshot")
    summary = os.path.join(folder, "summary.json")
    if os.path.exists(summary):
        json.load(open(summary))
    csv = os.path.join(folder, "diagnostics.csv")
    if os.path.exists(csv):
        text = open(csv).read()
        lines = text.split("\n")
        if lines[-1] != "":
            lines = lines[:-1]  # a row cut off by the kill: no newline, dropped by readers
        width = len(lines[0].split(","))
        for n, line in enumerate(lines[1:-1]):
            if len(line.split(",")) != width:
                fail(f"{csv} line {n + 2} is incomplete but ends in a newline")


reference = os.path.join(work, "kill_reference")
run(reference)

killed = os.path.join(work, "kill_victim")
# Kill once snapshot k exists, after a further delay (inside the next step or its output).
for k, delay in ((1, 0.0), (3, 0.01), (5, 0.03), (7, 0.002)):
    shutil.rmtree(killed, ignore_errors=True)
    signal_when_exists([vesicle, "run", "--output", killed, *settings],
                       os.path.join(killed, f"fields_{k:06d}.vtu"), signal.SIGKILL, delay)
    check_readable(killed)

checkpoints = sorted(os.listdir(os.path.join(killed, "checkpoints")))
if not checkpoints:
    fail("the killed run left no checkpoint; kill later")
p = subprocess.run([vesicle, "run", "--restart", killed, "--quiet"], capture_output=True,
                   text=True)
if p.returncode != 0:
    fail(f"restart failed: {p.stderr}")
subprocess.run([sys.executable, os.path.join(here, "compare_runs.py"), reference, killed],
               check=True)

# SIGINT: the current step is finished, a checkpoint and the summary are written, exit 130.
interrupted = os.path.join(work, "kill_interrupted")
shutil.rmtree(interrupted, ignore_errors=True)
code, stderr = signal_when_exists([vesicle, "run", "--output", interrupted, *settings],
                                  os.path.join(interrupted, "fields_000003.vtu"), signal.SIGINT)
summary = json.load(open(os.path.join(interrupted, "summary.json")))
saved = sorted(os.listdir(os.path.join(interrupted, "checkpoints")))
if code != 130 or summary["stop_reason"] != "interrupted" or \
        saved[-1] != f"checkpoint_{summary['steps']:06d}.vckp":
    fail(f"SIGINT: exit {code}, summary {summary}, checkpoints {saved}, {stderr}")
check_readable(interrupted)
# Restarted and killed again: the summary of the first stop is gone (it described a stop the run
# went past; readers of the folder must not take it for the run's).
signal_when_exists([vesicle, "run", "--restart", interrupted, "--quiet"],
                   os.path.join(interrupted, f"fields_{summary['steps'] + 2:06d}.vtu"),
                   signal.SIGKILL)
if os.path.exists(os.path.join(interrupted, "summary.json")):
    fail("a restarted, killed run still has the summary of its first stop")
check_readable(interrupted)

# Damaged checkpoints.
damaged = os.path.join(work, "kill_damaged")
shutil.rmtree(damaged, ignore_errors=True)
shutil.copytree(reference, damaged)
folder = os.path.join(damaged, "checkpoints")
names = sorted(os.listdir(folder))
newest = os.path.join(folder, names[-1])
data = bytearray(open(newest, "rb").read())
data[len(data) // 2] ^= 0xFF
open(newest, "wb").write(bytes(data))
p = subprocess.run([vesicle, "run", "--restart", damaged, "--quiet"], capture_output=True,
                   text=True)
if p.returncode != 0 or "is corrupt (checksum mismatch); trying an older checkpoint" not in p.stderr:
    fail(f"a damaged newest checkpoint was not skipped: exit {p.returncode}, {p.stderr}")
for name in os.listdir(folder):
    with open(os.path.join(folder, name), "r+b") as f:
        f.truncate(100)
p = subprocess.run([vesicle, "run", "--restart", damaged, "--quiet"], capture_output=True,
                   text=True)
last = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else ""
if p.returncode != 1 or not last.startswith(f"vesicle: error: cannot restart from '{damaged}': no valid checkpoint"):
    fail(f"damaged checkpoints were not refused: exit {p.returncode}, {p.stderr}")
print("killed runs left only complete results; the restart reproduced the reference bitwise")

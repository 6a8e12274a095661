"""A run whose run.log another process holds locked (flock, as a running run's sweep or array
task does) is left alone: `vesicle sweep --task` says so and exits 0 without starting it, and
the local sweep skips it (and runs the others as usual).

    check_run_lock.py VESICLE SWEEP_DIR INDEX RUN_NAME -- SWEEP_ARGUMENTS...

SWEEP_ARGUMENTS: the arguments of the local `vesicle sweep` of the same folder.
"""
import fcntl
import os
import subprocess
import sys


def main():
    vesicle, sweep_dir, index, name = sys.argv[1:5]
    sweep_arguments = sys.argv[sys.argv.index("--") + 1:]
    os.makedirs(os.path.join(sweep_dir, name), exist_ok=True)
    with open(os.path.join(sweep_dir, name, "run.log"), "a") as log:
        fcntl.flock(log, fcntl.LOCK_EX)
        task = subprocess.run([vesicle, "sweep", "--task", sweep_dir, "--task-index", index],
                              capture_output=True, text=True)
        local = subprocess.run([vesicle, "sweep", *sweep_arguments], capture_output=True,
                               text=True)
    print(task.stdout, task.stderr, local.stdout, local.stderr, sep="\n")
    failures = []
    expected = (f"vesicle sweep task {index}: run {name}: another process is running it (its "
                "run.log is locked); nothing to do\n")
    if task.returncode != 0 or task.stdout != expected:
        failures.append(f"--task: exit status {task.returncode}, stdout {task.stdout!r}, "
                        f"expected 0 and {expected!r}")
    if local.returncode != 0 or (f" {name}: skipped: another process is running it (its "
                                 "run.log is locked)\n") not in local.stdout:
        failures.append(f"local sweep: exit status {local.returncode}, no skip of {name}")
    if os.path.exists(os.path.join(sweep_dir, name, "summary.json")):
        failures.append(f"{name} ran although its run.log was locked")
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))


if __name__ == "__main__":
    main()

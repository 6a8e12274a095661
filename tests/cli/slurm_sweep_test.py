"""`vesicle sweep --scheduler slurm` against a real Slurm: starts munged, slurmctld and slurmd
(one node, this machine; configuration, key, state and logs in a temporary folder, free ports),
then

0. submits the sweep to a partition that does not exist: one-line error with sbatch's reason;
1. submits a 3-run sweep stopped at max_steps = 2 and waits for the array job;
2. submits it again with max_steps = 4: every task continues its run from its checkpoint;
3. submits it a third time (nothing to submit: every run has finished) and runs the written
   sweep.sbatch once more by hand (every task finds its run finished);
4. collects the tables (`vesicle sweep --collect`);
5. runs the same sweep with max_steps = 4 locally (`--jobs 2`, one OpenMP thread per run, as
   the Slurm tasks with --cpus-per-task 1) and compares: sweep.csv of both has the same rows
   and every column but wall_s equal as text (stop_reason, T, t, steps, E_K, E_GL, E_H,
   E_total, message at full precision); every Slurm run's summary.json says it restarted at
   step 2;

and stops the daemons (scontrol shutdown, then munged) in every case.

    slurm_sweep_test.py VESICLE CONFIG

Runs in the current folder (tests/cli/work), writing slurm_sweep/ and slurm_sweep_local/.
Needs the Debian packages slurm-wlm and munge, and root (slurmd starts jobs as their user).
"""
import csv
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time

GRID = ["--grid", "Re=3,1,0.3", "--set", "level=1", "--set", "pre_relax_steps=0",
        "--set", "output_interval=0", "--set", "checkpoint_interval=1"]
SLURM_DIR = "slurm_sweep"
LOCAL_DIR = "slurm_sweep_local"
WAIT_S = 300


def fail(message):
    sys.exit(f"FAILED: {message}")


def program(name):
    for folder in os.environ.get("PATH", "").split(":") + ["/usr/sbin", "/sbin"]:
        path = os.path.join(folder, name)
        if os.path.isfile(path) and os.access(path, os.X_OK):
            return path
    fail(f"{name} not found: install the Debian packages slurm-wlm and munge (scripts/setup.sh)")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run(command, env, check=True):
    result = subprocess.run(command, env=env, capture_output=True, text=True)
    print(f"$ {' '.join(command)}\n{result.stdout}{result.stderr}", end="", flush=True)
    if check and result.returncode != 0:
        fail(f"{' '.join(command)}: exit status {result.returncode}")
    return result


def wait_until(what, condition, timeout):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return
        time.sleep(0.5)
    fail(f"timed out after {timeout} s waiting for {what}")


class Cluster:
    """munged, slurmctld and slurmd on this machine, configured in `root`."""

    def __init__(self, root):
        self.root = root
        self.processes = []
        self.env = dict(os.environ, SLURM_CONF=os.path.join(root, "slurm.conf"))

    def start(self):
        root = self.root
        os.chmod(root, 0o755)  # munged wants every folder of its socket path searchable
        for sub in ("munge", "state", "spool"):
            os.mkdir(os.path.join(root, sub), 0o755)
        key = os.path.join(root, "munge", "munge.key")
        with open(os.open(key, os.O_WRONLY | os.O_CREAT, 0o400), "wb") as f:
            f.write(os.urandom(1024))
        self.socket = os.path.join(root, "munge", "munge.socket")
        self.spawn("munged", [program("munged"), "--foreground", f"--key-file={key}",
                              f"--socket={self.socket}",
                              f"--pid-file={root}/munge/munged.pid",
                              f"--seed-file={root}/munge/munged.seed",
                              f"--log-file={root}/munge/munged.log"])
        wait_until("munged's socket", lambda: os.path.exists(self.socket), 30)

        host = socket.gethostname().split(".")[0]
        user = os.environ.get("USER") or subprocess.run(
            ["id", "-un"], capture_output=True, text=True).stdout.strip()
        with open(self.env["SLURM_CONF"], "w") as f:
            f.write(f"""ClusterName=vesicle-test
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
AuthType=auth/munge
AuthInfo=socket={self.socket}
CredType=cred/munge
SlurmUser={user}
SlurmdUser={user}
StateSaveLocation={root}/state
SlurmdSpoolDir={root}/spool
SlurmctldPidFile={root}/slurmctld.pid
SlurmdPidFile={root}/slurmd.pid
SlurmctldLogFile={root}/slurmctld.log
SlurmdLogFile={root}/slurmd.log
# No cgroups in a container: processes tracked by their parents, no task binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
NodeName=vesicle-node NodeHostname={host} NodeAddr=127.0.0.1 CPUs={os.cpu_count()} State=UNKNOWN
PartitionName=vesicle-test Nodes=vesicle-node Default=YES MaxTime=INFINITE State=UP
""")
        self.spawn("slurmctld", [program("slurmctld"), "-D"])
        self.spawn("slurmd", [program("slurmd"), "-D", "-N", "vesicle-node"])

        def node_idle():
            state = subprocess.run([program("sinfo"), "-h", "-o", "%T"], env=self.env,
                                   capture_output=True, text=True).stdout.strip()
            return state == "idle"

        wait_until("the node to be idle (sinfo)", node_idle, 60)

    def spawn(self, name, command):
        log = open(os.path.join(self.root, f"{name}.out"), "w")
        self.processes.append((name, subprocess.Popen(command, env=self.env, stdout=log,
                                                      stderr=subprocess.STDOUT)))

    def stop(self):
        """scontrol shutdown stops slurmctld and slurmd; then munged. Each by its pid if it
        does not stop within 30 s."""
        if any(name == "slurmctld" and p.poll() is None for name, p in self.processes):
            subprocess.run([program("scontrol"), "shutdown"], env=self.env)
        for name, process in reversed(self.processes):
            if name == "munged":
                process.terminate()
            try:
                process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                print(f"{name} (pid {process.pid}) did not stop; killing it")
                process.kill()
                process.wait()
            print(f"{name} stopped (exit status {process.returncode})")

    def show_logs(self):
        for name in ("slurmctld.log", "slurmd.log"):
            path = os.path.join(self.root, name)
            if os.path.exists(path):
                with open(path) as f:
                    print(f"--- {name} (last lines)\n" + "".join(f.readlines()[-30:]))


def submit(vesicle, config, env, max_steps, expect):
    result = run([vesicle, "sweep", config, *GRID, "--set", f"max_steps={max_steps}",
                  "--scheduler", "slurm", "--partition", "vesicle-test", "--time", "10",
                  "--cpus-per-task", "1", "--output", SLURM_DIR], env)
    if expect not in result.stdout:
        fail(f"vesicle sweep --scheduler slurm printed no '{expect}'")
    if "as Slurm array job " not in result.stdout:
        return None
    return result.stdout.split("as Slurm array job ")[1].split()[0]


def wait_for_job(job, env):
    def gone():
        queued = subprocess.run([program("squeue"), "-h", "-j", job, "-o", "%i %T"], env=env,
                                capture_output=True, text=True)
        return queued.returncode == 0 and not queued.stdout.strip()

    wait_until(f"array job {job} to finish (squeue)", gone, WAIT_S)
    shown = run([program("scontrol"), "-o", "show", "job", job], env).stdout.splitlines()
    states = [field for line in shown for field in line.split() if field.startswith(
        ("JobState=", "ExitCode="))]
    if len(shown) != 3 or states != ["JobState=COMPLETED", "ExitCode=0:0"] * 3:
        fail(f"array job {job}: expected 3 tasks COMPLETED with exit code 0, got {states}")


def task_outputs(job):
    texts = []
    for index in range(3):
        with open(os.path.join(SLURM_DIR, "slurm", f"{job}_{index}.out")) as f:
            texts.append(f.read())
    return texts


def read_table(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main():
    vesicle, config = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    if os.geteuid() != 0:
        fail("needs root: slurmd starts the jobs as their user")
    started = time.monotonic()
    for folder in (SLURM_DIR, LOCAL_DIR):
        shutil.rmtree(folder, ignore_errors=True)
    root = tempfile.mkdtemp(prefix="vesicle-slurm-")
    cluster = Cluster(root)
    ok = False
    try:
        cluster.start()
        env = cluster.env
        print(f"cluster up in {time.monotonic() - started:.1f} s", flush=True)

        refused = run([vesicle, "sweep", config, *GRID, "--scheduler", "slurm", "--partition",
                       "no-such-partition", "--output", SLURM_DIR], env, check=False)
        expected = (f"vesicle: error: sbatch {os.path.abspath(SLURM_DIR)}/sweep.sbatch failed "
                    "(exit status 1): sbatch: error: invalid partition specified: "
                    "no-such-partition")
        if (refused.returncode != 1 or not refused.stderr.startswith(expected)
                or refused.stderr.count("\n") != 1):
            fail(f"a refused submission: exit status {refused.returncode}, stderr "
                 f"{refused.stderr!r}, expected 1 and one line starting {expected!r}")

        job = submit(vesicle, config, env, 2, "submitted 3 of 3 runs (0 already finished)")
        wait_for_job(job, env)
        for text in task_outputs(job):
            if ": starts (output in " not in text:
                fail(f"job {job}: a task did not start its run: {text!r}")

        job = submit(vesicle, config, env, 4, "submitted 3 of 3 runs (0 already finished)")
        wait_for_job(job, env)
        for text in task_outputs(job):
            if ": continues from its checkpoint" not in text:
                fail(f"job {job}: a task did not continue its run: {text!r}")

        submit(vesicle, config, env, 4, "all 3 runs in slurm_sweep have finished; nothing to submit")
        again = run([program("sbatch"), "--parsable", os.path.join(SLURM_DIR, "sweep.sbatch")],
                    env).stdout.strip().split(";")[0]
        wait_for_job(again, env)
        for text in task_outputs(again):
            if ": finished, nothing to do" not in text:
                fail(f"job {again}: a task ran a finished run: {text!r}")

        collected = run([vesicle, "sweep", "--collect", SLURM_DIR], env).stdout
        if "3 runs in slurm_sweep: 3 stopped, 0 unfinished, 0 not run, 0 failed" not in collected:
            fail("vesicle sweep --collect did not find 3 stopped runs")
        print(f"Slurm part done at {time.monotonic() - started:.1f} s", flush=True)
        ok = True
    finally:
        if not ok:
            cluster.show_logs()
        cluster.stop()
        shutil.rmtree(root, ignore_errors=True)

    run([vesicle, "sweep", config, *GRID, "--set", "max_steps=4", "--jobs", "2", "--output",
         LOCAL_DIR], dict(os.environ, OMP_NUM_THREADS="1"))
    on_slurm = read_table(os.path.join(SLURM_DIR, "sweep.csv"))
    local = read_table(os.path.join(LOCAL_DIR, "sweep.csv"))
    if [r["run"] for r in on_slurm] != [r["run"] for r in local] or len(local) != 3:
        fail(f"runs differ: {[r['run'] for r in on_slurm]} vs {[r['run'] for r in local]}")
    for s, l in zip(on_slurm, local):
        for column in s:
            if column != "wall_s" and s[column] != l[column]:
                fail(f"{s['run']}: {column} = {s[column]} on Slurm, {l[column]} locally")
        if s["stop_reason"] != "max_steps" or s["steps"] != "4":
            fail(f"{s['run']}: stopped by {s['stop_reason']} after {s['steps']} steps, "
                 f"expected max_steps after 4")
        with open(os.path.join(SLURM_DIR, s["run"], "summary.json")) as f:
            restarted = json.load(f).get("restarted_at_step")
        if restarted != 2:
            fail(f"{s['run']}: summary.json restarted_at_step = {restarted}, expected 2")
    print(f"3 runs equal on Slurm and locally (all columns but wall_s); "
          f"{time.monotonic() - started:.1f} s in all")


if __name__ == "__main__":
    main()

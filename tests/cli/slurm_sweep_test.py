"""`vesicle sweep --scheduler slurm` against a real Slurm: starts munged, slurmctld and slurmd
(one node, this machine; configuration, key, state and logs in a temporary folder, free ports),
then

0. submits the sweep to a partition that does not exist: one-line error with sbatch's reason;
1. submits a 3-run sweep stopped at max_steps = 2 and waits for the array job;
2. submits it again with max_steps = 4: every task continues its run from its checkpoint;
3. submits it a third time (nothing to submit: every run has finished) and runs the written
   sweep.sbatch once more by hand (every task finds its run finished);
4. collects the tables (`vesicle sweep --collect`);
5. submits a one-run sweep without a step limit, sends SIGTERM to its task's batch shell once
   the run has 3 steps (scancel --batch, the signal sbatch --signal=B:TERM@... sends before a
   time limit): the run stops as interrupted (task FAILED, exit code 130); submitted again
   with a step limit k + 2 (k: the steps it made), it continues from its checkpoint;
6. runs both sweeps locally to the same step limits (one OpenMP thread per run, as the Slurm
   tasks with --cpus-per-task 1; the first with `--jobs 2`) and compares: sweep.csv of each
   pair has the same rows and every column but wall_s equal as text (stop_reason, T, t,
   steps, E_K, E_GL, E_H, E_total, message at full precision); every Slurm run's
   summary.json says it restarted at step 2 (k for the interrupted one);

and cancels any job left and stops the daemons (scontrol shutdown, then munged) in every case.

    slurm_sweep_test.py VESICLE CONFIG

Runs in the current folder (tests/cli/work), writing slurm_sweep*/ there.
Needs the Debian packages slurm-wlm and munge, and root (slurmd starts jobs as their user).
"""
import csv
import json
import os
import pwd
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
INTERRUPTED_DIR = "slurm_sweep_interrupted"
INTERRUPTED_LOCAL_DIR = "slurm_sweep_interrupted_local"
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
        self.user = pwd.getpwuid(os.geteuid()).pw_name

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
        user = self.user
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
        """Cancels the jobs left; scontrol shutdown stops slurmctld and slurmd; then munged.
        Each by its pid if it does not stop within 30 s."""
        if any(name == "slurmctld" and p.poll() is None for name, p in self.processes):
            # slurmd's shutdown leaves running jobs alone: cancel them first.
            subprocess.run([program("scancel"), f"--user={self.user}"], env=self.env)

            def no_jobs():
                return not subprocess.run([program("squeue"), "-h"], env=self.env,
                                          capture_output=True, text=True).stdout.strip()

            try:
                wait_until("the jobs to be cancelled", no_jobs, 30)
            finally:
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


def wait_for_job(job, env, tasks=3, state="COMPLETED", exit_code="0:0"):
    def gone():
        queued = subprocess.run([program("squeue"), "-h", "-j", job, "-o", "%i %T"], env=env,
                                capture_output=True, text=True)
        return queued.returncode == 0 and not queued.stdout.strip()

    wait_until(f"array job {job} to finish (squeue)", gone, WAIT_S)
    shown = run([program("scontrol"), "-o", "show", "job", job], env).stdout.splitlines()
    states = [field for line in shown for field in line.split() if field.startswith(
        ("JobState=", "ExitCode="))]
    if len(shown) != tasks or states != [f"JobState={state}", f"ExitCode={exit_code}"] * tasks:
        fail(f"array job {job}: expected {tasks} tasks {state} with exit code {exit_code}, "
             f"got {states}")


def interrupt_and_continue(vesicle, config, env):
    """A run without a step limit, stopped by SIGTERM to the task's batch shell (as
    --signal=B:TERM@... does before a time limit): exec made the run that shell, so it writes
    its checkpoint and stops as interrupted (exit status 130); submitted again with a step limit
    2 steps further, it continues from that checkpoint. Returns the steps of the second part's
    end."""
    command = [vesicle, "sweep", config, "--grid", "Re=3", *GRID[2:], "--scheduler", "slurm",
               "--output", INTERRUPTED_DIR]
    job = run(command + ["--set", "max_steps=0"], env).stdout.split(
        "as Slurm array job ")[1].split()[0]
    diagnostics = os.path.join(INTERRUPTED_DIR, "Re=3", "diagnostics.csv")

    def three_steps():
        return os.path.exists(diagnostics) and len(open(diagnostics).readlines()) >= 5

    wait_until("3 steps of the run", three_steps, WAIT_S)
    run([program("scancel"), "--batch", "--signal=TERM", job], env)
    wait_for_job(job, env, tasks=1, state="FAILED", exit_code="130:0")
    with open(os.path.join(INTERRUPTED_DIR, "Re=3", "summary.json")) as f:
        summary = json.load(f)
    if summary["stop_reason"] != "interrupted":
        fail(f"SIGTERM to the task: stop_reason {summary['stop_reason']}, expected interrupted")
    steps = summary["steps"] + 2
    job = run(command + ["--set", f"max_steps={steps}"], env).stdout.split(
        "as Slurm array job ")[1].split()[0]
    wait_for_job(job, env, tasks=1)
    with open(os.path.join(INTERRUPTED_DIR, "slurm", f"{job}_0.out")) as f:
        if ": continues from its checkpoint" not in f.read():
            fail(f"job {job}: the interrupted run did not continue from its checkpoint")
    return summary["steps"], steps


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
    for folder in (SLURM_DIR, LOCAL_DIR, INTERRUPTED_DIR, INTERRUPTED_LOCAL_DIR):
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
        interrupted_at, continued_to = interrupt_and_continue(vesicle, config, env)
        run([vesicle, "sweep", "--collect", INTERRUPTED_DIR], env)
        print(f"Slurm part done at {time.monotonic() - started:.1f} s", flush=True)
        ok = True
    finally:
        if not ok:
            cluster.show_logs()
        cluster.stop()
        shutil.rmtree(root, ignore_errors=True)

    local_env = dict(os.environ, OMP_NUM_THREADS="1")
    run([vesicle, "sweep", config, *GRID, "--set", "max_steps=4", "--jobs", "2", "--output",
         LOCAL_DIR], local_env)
    compare(SLURM_DIR, LOCAL_DIR, 3, 4, 2)
    run([vesicle, "sweep", config, "--grid", "Re=3", *GRID[2:], "--set",
         f"max_steps={continued_to}", "--output", INTERRUPTED_LOCAL_DIR], local_env)
    compare(INTERRUPTED_DIR, INTERRUPTED_LOCAL_DIR, 1, continued_to, interrupted_at)
    print(f"runs equal on Slurm and locally (all columns but wall_s); "
          f"{time.monotonic() - started:.1f} s in all")


def compare(slurm_dir, local_dir, runs, steps, restarted_at):
    """sweep.csv of `slurm_dir` and `local_dir`: the same `runs` runs, each stopped at max_steps
    after `steps` steps, every column but wall_s equal; the Slurm runs restarted at step
    `restarted_at`."""
    on_slurm = read_table(os.path.join(slurm_dir, "sweep.csv"))
    local = read_table(os.path.join(local_dir, "sweep.csv"))
    if [r["run"] for r in on_slurm] != [r["run"] for r in local] or len(local) != runs:
        fail(f"runs differ: {[r['run'] for r in on_slurm]} vs {[r['run'] for r in local]}")
    for s, l in zip(on_slurm, local):
        for column in s:
            if column != "wall_s" and s[column] != l[column]:
                fail(f"{slurm_dir}/{s['run']}: {column} = {s[column]} on Slurm, {l[column]} "
                     "locally")
        if s["stop_reason"] != "max_steps" or s["steps"] != str(steps):
            fail(f"{slurm_dir}/{s['run']}: stopped by {s['stop_reason']} after {s['steps']} "
                 f"steps, expected max_steps after {steps}")
        with open(os.path.join(slurm_dir, s["run"], "summary.json")) as f:
            restarted = json.load(f).get("restarted_at_step")
        if restarted != restarted_at:
            fail(f"{slurm_dir}/{s['run']}: summary.json restarted_at_step = {restarted}, "
                 f"expected {restarted_at}")
    print(f"{slurm_dir}: {runs} runs equal to {local_dir}")


if __name__ == "__main__":
    main()

"""Starting a vesicle command and signalling it at a chosen moment, for the kill-and-restart
tests: the moment is when a file the command writes (a snapshot, a progress file) exists."""
import os
import subprocess
import sys
import time


def signal_when_exists(command, path, sig, delay=0.0):
    """Runs `command`, waits until `path` exists and `delay` seconds more, sends `sig` and returns
    (exit code, stderr). Exits the test if the command ends before `path` exists."""
    p = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    while not os.path.exists(path):
        if p.poll() is not None:
            sys.exit(f"{' '.join(command)} ended (exit {p.returncode}) before {path} existed: "
                     f"{p.stderr.read()}")
        time.sleep(0.002)
    time.sleep(delay)
    p.send_signal(sig)
    _, stderr = p.communicate()
    return p.returncode, stderr

"""SIGKILL a run of hfpd at once, with all its ranks (tests/scripts)."""
import os
import signal
import subprocess
import time


def job_pids(hfpd, out):
    """The processes running hfpd on the output folder @p out (the ranks
    and their launcher)."""
    found = subprocess.run(["pgrep", "-f", hfpd + " .*" + out],
                           capture_output=True, text=True).stdout.split()
    return [int(p) for p in found]


def kill_job(process, hfpd, out):
    """Kill @p process (hfpd, or mpiexec running it) and every process of
    its job, and wait for it. A rank that the launcher was still starting
    when the others died is caught on a later pass; killing the launcher
    too keeps it from starting more (Open MPI's mpiexec killed alone
    leaves its ranks running)."""
    deadline = time.time() + 20
    while time.time() < deadline:
        pids = job_pids(hfpd, out)
        if process.pid not in pids and process.poll() is None:
            pids.append(process.pid)
        for pid in pids:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        if process.poll() is not None and not job_pids(hfpd, out):
            break
        time.sleep(0.05)
    process.wait(timeout=60)

"""The campaign's engine: trials as tasks on Dask distributed (Debian's python3-distributed).

By default a LocalCluster of `jobs` single-threaded worker processes on this machine; with
`scheduler` ("tcp://HOST:PORT", a `dask-scheduler`) the workers of that cluster, each on a machine
with the package built at the same path as here and the output directory at the same path
(shared, or not: each task sends its trial.json and trial.csv back, and they are written here).

Each task runs one trial (scripts/run_trial) and measures it where it ran, with the campaign's own
measure function, sent along with the task; the results come back as each trial ends. A trial
that fails for want of the machinery (INFRASTRUCTURE: the launch failed, the trial hung, a process
of it crashed) is run once more, its first attempt kept in attempt_1/, and counted apart from the
mission's failures if it fails so again. With `resume`, a trial whose directory already holds a
finished outcome of the same scenario content, launch arguments and seed (trial_key.json) is not
run again.
"""
import json
import logging
import math
import os
import shutil
import subprocess
import sys
import time

INFRASTRUCTURE = ("launch_failed", "hung", "crashed")
KEY_FILE = "trial_key.json"
RETURNED_FILES = ("trial.json", "trial.csv")


def trial_key(spec):
    return {"scenario_digest": spec["digest"], "seed": spec["seed"]}


def is_resumable(spec):
    """Whether the trial directory holds a finished trial of the same key."""
    try:
        with open(os.path.join(spec["trial_dir"], KEY_FILE)) as f:
            recorded = json.load(f)
        with open(os.path.join(spec["trial_dir"], "trial.json")) as f:
            status = json.load(f).get("status")
    except (OSError, ValueError):
        return False
    return recorded == trial_key(spec) and status not in INFRASTRUCTURE


def measure_safely(measure, spec):
    try:
        m = measure(spec["kind"], spec["trial_dir"])
    except (OSError, ValueError, KeyError, IndexError) as error:
        m = {"seed": spec["seed"], "status": "unreadable", "reason": str(error),
             "success": False}
    m["seed"] = spec["seed"]
    return m


def end_with_parent():
    """In a trial's run_trial, before it starts: SIGTERM when the worker that runs it dies (a
    campaign interrupted, a worker killed), which run_trial answers by stopping the trial's
    processes. Linux's PR_SET_PDEATHSIG; elsewhere nothing."""
    import ctypes
    import signal
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGTERM))  # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError):
        pass


def run_task(spec, measure, stall_s):
    """Runs one trial where the task landed (a worker), retrying it once on an infrastructure
    failure; returns (spec id, measures, the files to send back)."""
    trial_dir = spec["trial_dir"]
    env = dict(os.environ, TRIAL_STALL_S="%d" % math.ceil(stall_s),  # whole seconds PATH="/usr/bin:" + os.environ["PATH"],
               ROS_IP=os.environ.get("ROS_IP", "127.0.0.1"))
    first_attempt = trial_dir.rstrip("/") + ".attempt_1"
    shutil.rmtree(first_attempt, ignore_errors=True)
    for attempt in (1, 2):
        shutil.rmtree(trial_dir, ignore_errors=True)
        started = time.monotonic()
        subprocess.run(spec["command"], env=env, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, preexec_fn=end_with_parent)
        wall_s = time.monotonic() - started
        try:
            status = json.load(open(os.path.join(trial_dir, "trial.json"))).get("status")
        except (OSError, ValueError):
            status = "launch_failed"
        if status not in INFRASTRUCTURE or attempt == 2:
            break
        shutil.move(trial_dir, first_attempt)
    if os.path.isdir(first_attempt):
        shutil.move(first_attempt, os.path.join(trial_dir, "attempt_1"))
    m = measure_safely(measure, spec)
    m["attempts"] = attempt
    m["wall_s"] = wall_s
    m["worker_pid"] = os.getpid()
    m["infrastructure"] = m.get("status") in INFRASTRUCTURE
    if not m["infrastructure"]:
        with open(os.path.join(trial_dir, KEY_FILE), "w") as f:
            json.dump(trial_key(spec), f)
    if m["success"] and os.path.exists(os.path.join(trial_dir, "trial.bag")):
        os.remove(os.path.join(trial_dir, "trial.bag"))  # bags are kept for failures only
    files = {}
    for name in RETURNED_FILES + (KEY_FILE,):
        path = os.path.join(trial_dir, name)
        if os.path.exists(path):
            files[name] = open(path).read()
    return spec["id"], m, files


def receive_files(spec, files):
    """Writes the files a task sent back, where this machine does not see them already (a worker
    on another machine, the output directory not shared)."""
    os.makedirs(spec["trial_dir"], exist_ok=True)
    for name, text in files.items():
        path = os.path.join(spec["trial_dir"], name)
        if not os.path.exists(path):
            with open(path, "w") as f:
                f.write(text)


class Progress(object):
    """One line per finished trial: a bar, the count, the trial's outcome, success so far, the
    infrastructure failures, and the time left at the rate so far."""

    def __init__(self, total, label="campaign"):
        self.total, self.label = total, label
        self.done = self.successes = self.flown = self.infrastructure = self.resumed = 0
        self.started = time.monotonic()

    def update(self, name, m, resumed=False):
        self.done += 1
        self.resumed += int(resumed)
        if m.get("infrastructure"):
            self.infrastructure += 1
        else:
            self.flown += 1
            self.successes += int(m["success"])
        run = self.done - self.resumed
        elapsed = time.monotonic() - self.started
        left = elapsed / run * (self.total - self.done) if run else 0.0
        width = 20
        filled = int(round(width * self.done / max(1, self.total)))
        outcome = m["status"] if m["success"] else "%s (FAILED: %s)" % (m["status"], m["reason"])
        if m.get("infrastructure"):
            attempts = m["attempts"] if m["attempts"] is not None else "unknown"
            outcome = "%s (INFRASTRUCTURE, %s attempts: %s)" % (m["status"], attempts,
                                                                m["reason"])
        print("%s: [%d/%d] |%s%s| %s seed %s: %s%s; success so far %.0f%%%s; ~%.0f s left" % (
            self.label, self.done, self.total, "#" * filled, "." * (width - filled), name,
            m["seed"], outcome, " (resumed)" if resumed else "",
            100.0 * self.successes / max(1, self.flown),
            "; %d infrastructure failures" % self.infrastructure if self.infrastructure else "",
            left), flush=True)


def start_client(jobs, scheduler):
    """A Dask client: of the cluster at `scheduler`, else of a LocalCluster of `jobs` workers."""
    from distributed import Client, LocalCluster
    import cloudpickle
    # The engine travels with its tasks, and so do the package's other script modules a measure
    # uses (deck_landing_metrics): a worker needs the package built, not this folder on its
    # Python path.
    here = os.path.dirname(os.path.realpath(__file__))
    for name, module in list(sys.modules.items()):
        path = getattr(module, "__file__", None)
        if name != "__main__" and path and os.path.dirname(os.path.realpath(path)) == here:
            cloudpickle.register_pickle_by_value(module)
    if scheduler:
        return Client(scheduler), None
    # Worker processes, as a remote cluster's: the tasks and the measure travel pickled, as they
    # would to another machine. Their logs are silenced below CRITICAL: a loaded machine's worker
    # slower than the nanny's 5 s to exit at the end is killed, with a traceback that says nothing
    # of the trials (a task's own error comes back with its result).
    cluster = LocalCluster(n_workers=max(1, jobs), threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=logging.CRITICAL,
                           # a worker runs trials as subprocesses; its own memory stays small
                           memory_limit=0)
    return Client(cluster), cluster


def run_trials(specs, measure, jobs=2, scheduler=None, stall_s=20.0, resume=False,
               label="campaign"):
    """Runs `specs` (dicts: id, name, kind, seed, trial_dir, command, digest) and yields
    (spec, measures) as each trial ends (resumed ones first)."""
    progress = Progress(len(specs), label)
    todo = []
    for spec in specs:
        if resume and is_resumable(spec):
            m = measure_safely(measure, spec)
            m.update(attempts=0, infrastructure=False)
            progress.update(spec["name"], m, resumed=True)
            yield spec, m
        else:
            todo.append(spec)
    if not todo:
        return
    from distributed import as_completed
    client, cluster = start_client(jobs, scheduler)
    progress.started = time.monotonic()  # the time left: at the rate of the trials, not start-up
    try:
        futures = {client.submit(run_task, spec, measure, stall_s, pure=False,
                                 key="trial-%s" % spec["id"]): spec for spec in todo}
        for future in as_completed(futures):
            spec = futures[future]
            try:
                _, m, files = future.result()
            except Exception as error:  # noqa: B902 - a task's worker died under it, repeatedly
                m = {"seed": spec["seed"], "status": "crashed", "success": False,
                     "reason": "the task failed on its workers: %s: %s" % (
                         type(error).__name__, error), "attempts": None, "infrastructure": True}
                files = {}
            receive_files(spec, files)
            progress.update(spec["name"], m)
            yield spec, m
    finally:
        client.close()
        if cluster is not None:
            cluster.close()

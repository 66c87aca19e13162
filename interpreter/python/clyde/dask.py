"""Parameter sweeps of a Clyde model on a Dask cluster (docs/python.md).

sweep() splits a grid of points (values of parameters and initial values)
into batches, one Dask task each. A task loads the model on its worker once
(the worker process keeps the loaded Session for the following tasks of the
same model) and runs its points one by one, as a plain Session would; the
client puts the batches' final values and trajectories back together, in
grid order, as NumPy arrays. A worker that dies loses nothing: Dask reruns
the tasks it held elsewhere. A run that fails is reported for its point.
"""
import collections
import dataclasses
import hashlib
import math
import os
import tempfile
import threading
import uuid

import numpy as np

import clyde

# Grid points per task, at most. From tests/python/bench_dask.py
# (docs/python.md, "Choosing the batch size"): a Dask task costs 3.7 to
# 5.5 ms of CPU beyond its runs (scheduling, pickling, the round trips),
# against 0.73 ms for a run of the three-link arm over 2 s; 128 points
# keep that overhead near a twentieth.
DEFAULT_BATCH = 128
# Tasks per worker thread, at least, when the grid is small enough that
# DEFAULT_BATCH would leave some idle: a balanced load, and a worker that
# dies takes a small share of the sweep with it.
_TASKS_PER_THREAD = 4


def local_client(workers=None, **cluster_options):
    """A Client of a new LocalCluster on this machine: `workers` processes
    (default: one per core) of one thread each, listening on the loopback
    interface only. Closing the client stops it."""
    from distributed import Client

    # The scheduler and the workers serve HTTP (their dashboards, or the
    # page saying bokeh is missing) on every interface unless told where.
    options = dict(n_workers=workers or os.cpu_count(), threads_per_worker=1,
                   processes=True, host="127.0.0.1", dashboard_address="127.0.0.1:0",
                   worker_dashboard_address="127.0.0.1:0")
    options.update(cluster_options)
    return Client(**options)


def product(axes):
    """The grid of every combination of `axes` ({NAME: values}), as sweep()
    takes it ({NAME: one value per point}); the first name varies slowest,
    as in nested for loops."""
    names = list(axes)
    mesh = np.meshgrid(*(np.asarray(axes[n], dtype=float) for n in names), indexing="ij")
    return {n: m.ravel() for n, m in zip(names, mesh)}


class SweepResult:
    """A sweep's results, one entry per grid point in grid order.

    grid[NAME], final[NAME], t_reached: arrays of shape (n,); final holds
    each output's value at the end of its run (NaN when the run failed).
    trajectories[NAME]: shape (n, m), each run's stored samples, NaN after
    a failure; t: the m sample times (shape (n, m) instead, NaN-padded, when
    the runs' times differ). errors[i]: None, or why point i's run failed;
    ok: a boolean array, True where it did not. r["NAME"] is final[NAME]."""

    def __init__(self, grid, final, trajectories, t, t_reached, errors):
        self.grid, self.final, self.trajectories = grid, final, trajectories
        self.t, self.t_reached, self.errors = t, t_reached, errors
        self.ok = np.array([e is None for e in errors], dtype=bool)

    def __len__(self):
        return len(self.errors)

    def __getitem__(self, name):
        return self.final[name]

    def __repr__(self):
        return (f"<clyde.dask.SweepResult: {len(self)} points, {int((~self.ok).sum())} failed,"
                f" final {list(self.final)}, trajectories {list(self.trajectories)}>")


def sweep(model_files, grid, outputs=(), client=None, *, simu, trajectories=(),
          commands="", batch_size=None, workers=None):
    """Runs the model once per grid point on a Dask cluster.

    model_files: what `syst` takes (a name or a list): every argument that
    names a file here (as `syst` finds it: as given or with .t, here, then
    on CLYDE_PATH) is read here and shipped to the workers; any other
    (a native block, `arm`) is passed to `syst` on the workers as it is.
    grid: {NAME: values}, one value per point, all of one length (product()
    makes every combination); a state's values are its initial values
    (`init`), any other name's a parameter's (`par`). outputs: variables
    whose final values are kept; trajectories: variables whose whole runs
    are kept. simu: (T0, T1) or (T0, T1, DT), as `simu` takes them.
    commands: command lines run after `syst` when a worker loads the model
    (algor, error, par ...). client: a distributed.Client, whichever cluster
    it is connected to; None starts local_client(workers) for this sweep.
    batch_size: grid points per task (default: DEFAULT_BATCH, fewer when
    the grid is small). Returns a SweepResult; raises clyde.Error when the
    model does not load or a name is unknown."""
    lengths = {n: np.asarray(grid[n]).size for n in grid}
    if len(set(lengths.values())) > 1:
        raise ValueError(f"the grid's names have different numbers of values: {lengths}")
    t0, t1, dt = _simu_args(simu)
    model = _model(model_files, list(grid), _names(outputs), _names(trajectories), commands)
    values = np.column_stack([np.asarray(grid[n], dtype=float).ravel() for n in grid]) \
        if grid else np.zeros((0, 0))
    if client is None:
        with local_client(workers) as own:
            return _sweep(own, model, grid, values, (t0, t1, dt), batch_size)
    return _sweep(client, model, grid, values, (t0, t1, dt), batch_size)


def _sweep(client, model, grid, values, times, batch_size):
    n = values.shape[0]
    if batch_size is None:
        threads = max(1, sum(client.nthreads().values()))
        batch_size = max(1, min(DEFAULT_BATCH, math.ceil(n / (_TASKS_PER_THREAD * threads))))
    # Keys name the sweep and the batch (clyde-sweep-TOKEN-INDEX), so that
    # the dashboard and the logs say which batch a task ran.
    token = uuid.uuid4().hex
    futures = [client.submit(_run_batch, model, values[i:i + batch_size], times,
                             key=f"clyde-sweep-{token}-{i // batch_size}", pure=False)
               for i in range(0, n, batch_size)]
    try:
        batches = client.gather(futures)
    finally:
        client.cancel(futures)
    return _assemble(model, grid, n, batches)


def _names(names):
    return (names,) if isinstance(names, str) else tuple(names)


def _simu_args(simu):
    if len(simu) not in (2, 3):
        raise ValueError(f"simu takes (T0, T1) or (T0, T1, DT), not {simu!r}")
    return float(simu[0]), float(simu[1]), float(simu[2]) if len(simu) == 3 else 0.0


# What a worker needs to load the model: the shipped files' texts, the syst
# arguments (a shipped file's as its index into files), the commands and the
# names; `key` identifies it for the worker's cache.
@dataclasses.dataclass(frozen=True, repr=False)
class _Model:
    files: tuple       # ((original path, base name, text), ...)
    syst: tuple        # (("file", NAME_PREFIX, index) or ("as is", ARG), ...)
    commands: str
    grid: tuple
    outputs: tuple
    trajectories: tuple
    key: str

    def __repr__(self):  # what a worker's log says of a failed task's argument
        names = [e[1] if e[0] == "as is" else e[1] + self.files[e[2]][0] for e in self.syst]
        return f"<clyde model {' '.join(names)} ({self.key[:12]})>"


def _model(model_files, grid, outputs, trajectories, commands):
    files, syst = [], []
    for arg in _names(model_files):
        # NAME=FILE names the loaded system; FILE alone keeps its own name.
        prefix, _, target = arg.partition("=") if "=" in arg.split("(")[0] else ("", "", arg)
        path = _find(target)
        if path is None:
            syst.append(("as is", arg))
            continue
        with open(path, encoding="utf-8") as f:
            files.append((path, os.path.basename(path), f.read()))
        syst.append(("file", prefix + "=" if prefix else "", len(files) - 1))
    identity = repr((files, syst, commands, grid, outputs, trajectories))
    key = hashlib.sha256(identity.encode()).hexdigest()
    return _Model(tuple(files), tuple(syst), commands, tuple(grid), outputs, trajectories, key)


def _find(name):
    """The file `syst NAME` would load from here, or None: NAME or NAME.t,
    in any letter case, here then in each directory of CLYDE_PATH."""
    if os.path.isabs(name):
        dirs = [""]
    else:
        dirs = ["."] + [d for d in os.environ.get("CLYDE_PATH", "").split(":") if d]
    for d in dirs:
        for candidate in (name, name + ".t"):
            path = os.path.join(d, candidate)
            if os.path.isfile(path):
                return path
            folder, base = os.path.split(path)
            try:
                matches = [e for e in os.listdir(folder or ".") if e.lower() == base.lower()]
            except OSError:
                continue
            for m in matches:
                if os.path.isfile(os.path.join(folder, m)):
                    return os.path.join(folder, m)
    return None


# --- On the workers -------------------------------------------------------

# A model loaded in a session, with how its grid names are set.
@dataclasses.dataclass
class _Loaded:
    session: clyde.Session
    pars: list      # indices of the grid's parameters
    inits: list     # indices of the grid's states


# Loaded models of this worker process, free for a task: model key -> the
# sessions not in use (one per worker thread that ran the model at once).
# The least recently used models beyond _CACHED_MODELS are let go.
_CACHED_MODELS = 4
_free = collections.OrderedDict()
_free_lock = threading.Lock()
# Models loaded by this process, by key: how many times (the tests check
# that a worker loads a model once, whatever the number of its tasks).
_loads = collections.Counter()


def _acquire(model):
    with _free_lock:
        sessions = _free.get(model.key)
        if sessions:
            _free.move_to_end(model.key)
            return sessions.pop()
    return _load(model)


def _release(model, loaded):
    with _free_lock:
        _free.setdefault(model.key, []).append(loaded)
        _free.move_to_end(model.key)
        while len(_free) > _CACHED_MODELS:
            _free.popitem(last=False)


def _load(model):
    _loads[model.key] += 1
    s = clyde.Session()
    with tempfile.TemporaryDirectory(prefix="clyde-sweep-") as tmp:
        args, shipped = [], {}
        for entry in model.syst:
            if entry[0] == "as is":
                args.append(entry[1])
                continue
            original, base, text = model.files[entry[2]]
            # Each file in a folder of its own: two files may share a name.
            folder = os.path.join(tmp, str(entry[2]))
            os.makedirs(folder, exist_ok=True)
            path = os.path.join(folder, base)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            shipped[path] = original
            args.append(entry[1] + path)
        try:
            s.run("syst " + " ".join(args))
            if model.commands:
                s.run(model.commands)
            stored = list(dict.fromkeys(model.outputs + model.trajectories))
            if stored:
                s.run("store " + " ".join(stored))
            pars, inits = [], []
            for i, name in enumerate(model.grid):
                try:
                    s.run(f"init {name}")
                    inits.append(i)
                except clyde.Error:
                    s.run(f"par {name}")  # raises, naming it, when it is neither
                    pars.append(i)
        except clyde.Error as e:
            # The message names the files as the client does, not their copies.
            message = str(e)
            for path, original in shipped.items():
                message = message.replace(path, original)
            raise clyde.Error(message) from None
    return _Loaded(s, pars, inits)


def _run_batch(model, values, times):
    """One task: the runs of `values` (a row per grid point) in a session of
    this worker's; returns the points' outputs as arrays (see _assemble)."""
    loaded = _acquire(model)
    try:
        return _run_points(loaded, model, values, times)
    finally:
        _release(model, loaded)


def _run_points(loaded, model, values, times):
    s, names = loaded.session, model.grid
    final = np.full((len(values), len(model.outputs)), np.nan)
    runs, errors, t_reached = [], [], np.full(len(values), np.nan)
    for i, row in enumerate(values):
        run, error = None, None
        try:
            if loaded.pars:
                s.par(**{names[j]: row[j] for j in loaded.pars})
            if loaded.inits:
                s.init(**{names[j]: row[j] for j in loaded.inits})
            run = s.simu(*times)
        except clyde.SimulationError as e:  # kept up to the failure
            run, error = e.run, e.run.failure
        except clyde.Error as e:  # refused before its first step
            error = str(e)
        errors.append(error)
        if run is None:
            runs.append(None)
            continue
        t_reached[i] = run.t_reached
        if error is None:
            final[i] = [run[name][-1] for name in model.outputs]
        runs.append((np.array(run.t), np.column_stack([run[name] for name in model.trajectories]))
                    if model.trajectories else None)
    return final, runs, errors, t_reached


# --- Back on the client ---------------------------------------------------

def _assemble(model, grid, n, batches):
    final = np.concatenate([b[0] for b in batches]) if batches \
        else np.zeros((0, len(model.outputs)))
    runs = [r for b in batches for r in b[1]]
    errors = [e for b in batches for e in b[2]]
    t_reached = np.concatenate([b[3] for b in batches]) if batches else np.zeros(0)
    t, trajectories = _trajectories(model.trajectories, runs, errors)
    return SweepResult(
        grid={name: np.asarray(grid[name], dtype=float).ravel().copy() for name in model.grid},
        final={name: final[:, j].copy() for j, name in enumerate(model.outputs)},
        trajectories=trajectories, t=t, t_reached=t_reached, errors=errors)


def _trajectories(names, runs, errors):
    """The runs' samples as (n, m) arrays, NaN where a run has none. t is
    the shared times (m,) when every complete run has the same and every
    failed one a beginning of them, but for its last sample, at the failure
    (dropped then: t_reached says where the run stopped); (n, m) otherwise,
    every sample kept."""
    if not names:
        return None, {}
    complete = [r for r, e in zip(runs, errors) if r is not None and e is None]
    shared = complete[0][0] if complete else None
    rows = [0 if r is None else len(r[0]) for r in runs]
    for i, (r, e) in enumerate(zip(runs, errors)):
        if shared is None or r is None:
            continue
        n = len(r[0])
        if e is None and n == len(shared) and np.array_equal(r[0], shared):
            continue
        if e is not None and n <= len(shared) + 1 and np.array_equal(r[0][:n - 1], shared[:n - 1]):
            rows[i] = n if n <= len(shared) and r[0][n - 1] == shared[n - 1] else n - 1
            continue
        shared = None
    if shared is None:
        rows = [0 if r is None else len(r[0]) for r in runs]
    m = len(shared) if shared is not None else max(rows, default=0)
    columns = np.full((len(names), len(runs), m), np.nan)
    times = None if shared is not None else np.full((len(runs), m), np.nan)
    for i, r in enumerate(runs):
        if r is None:
            continue
        columns[:, i, :rows[i]] = r[1][:rows[i]].T
        if times is not None:
            times[i, :rows[i]] = r[0]
    return (shared if shared is not None else times), \
        {name: np.ascontiguousarray(columns[j]) for j, name in enumerate(names)}

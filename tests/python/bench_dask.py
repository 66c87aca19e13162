"""Sweep throughput on a Dask LocalCluster against the same runs made one by
one in this process, and the per-task overhead (docs/python.md, "Choosing
the batch size"). Figures, to be read; CTest runs it briefly so that it
keeps working.

    PYTHONPATH=build/python CLYDE_PATH=scripts/thesis:tests/e2e/cases \\
        /usr/bin/python3 tests/python/bench_dask.py [--workers 2] [--points 512]

For each model, times N runs one by one in one Session (r: seconds per
run, the best of three) and the prompt's `sweep` of the same N points on W
threads in this process (the best of three), then sweeps of the same N points on the cluster
at several batch sizes b (after one sweep that loads the model on every
worker). With W workers, a sweep takes about T(b) = c + N/W (r' + o/b):
c its fixed cost (submitting, gathering, assembling), r' a run on a
worker, o a task's overhead beyond its runs; a least-squares fit of
T W / N against 1/b gives o (the slope) and r' + c W / N (the intercept).
A one-point sweep's time is c + o + r', its latency. The same fit of the
CPU time the processes used per run (this one: client, scheduler,
nannies; and the workers) gives a task's CPU cost, less changed than wall
times by a machine's other load. Exits 77 (CTest's SKIP_RETURN_CODE) when
Dask cannot be imported."""
import argparse
import os
import sys
import time

try:
    import distributed  # noqa: F401
except ImportError as e:
    print(f"skipped: Dask cannot be imported ({e}); install Debian's python3-distributed",
          file=sys.stderr)
    sys.exit(77)

import numpy as np

import clyde
import clyde.dask

MODELS = {
    # The three-link arm of the thesis (section 3.3), 2 s from rest at its
    # listing's defaults, the masses swept.
    "arm": dict(files=["ThreeLinkSys", "MQValue", "ConnectingSys"], name="m3[MQValue]",
                values=(5.0, 15.0), simu=(0, 2, 0.01), outputs=["theta2"]),
    # x' = -k x over 1 s at the default store interval: a run of a few
    # microseconds' work, so a sweep's time is nearly all overhead.
    "decay": dict(files=["decay"], name="k", values=(0.5, 4.0), simu=(0, 1, 0.1),
                  outputs=["x"]),
}


def one_by_one(model, values):
    s = clyde.Session()
    s.run("syst " + " ".join(model["files"]))
    s.run("store " + " ".join(model["outputs"]))  # as the sweep's workers do
    start, cpu = time.perf_counter(), time.process_time()
    for v in values:
        s.par(**{model["name"]: v})
        r = s.simu(*model["simu"])
        [r[n][-1] for n in model["outputs"]]
    return ((time.perf_counter() - start) / len(values),
            (time.process_time() - cpu) / len(values))


def threaded(model, values, jobs):
    """Seconds per run of the prompt's sweep of the same points in this
    process on `jobs` threads (the model cloned for each)."""
    s = clyde.Session()
    s.run("syst " + " ".join(model["files"]))
    t0, t1, dt = model["simu"]
    command = (f"sweep {model['name']} {values[0]!r} {values[-1]!r} {len(values)} -> "
               + " ".join(model["outputs"]) + f" simu {t0} {t1} {dt} jobs {jobs}")
    start = time.perf_counter()
    s.run(command)
    return (time.perf_counter() - start) / len(values)


def cpu_seconds(pids):
    """User and system CPU seconds the processes `pids` have used (Linux
    /proc; the scheduler, client and nannies are this process)."""
    tick = os.sysconf("SC_CLK_TCK")
    total = 0
    for pid in pids:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        total += int(fields[11]) + int(fields[12])  # utime, stime
    return total / tick


def on_dask(client, model, values, batch):
    """(wall seconds, CPU seconds of this process and the workers) of a sweep."""
    pids = [os.getpid()] + list(client.run(os.getpid).values())
    cpu, start = cpu_seconds(pids), time.perf_counter()
    r = clyde.dask.sweep(model["files"], {model["name"]: values}, model["outputs"], client,
                         simu=model["simu"], batch_size=batch)
    elapsed, cpu = time.perf_counter() - start, cpu_seconds(pids) - cpu
    assert r.ok.all(), r.errors
    return elapsed, cpu


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--points", type=int, default=512)
    p.add_argument("--batches", default="1,4,16,64,256")
    p.add_argument("--models", default="arm,decay")
    args = p.parse_args()
    batches = [int(b) for b in args.batches.split(",")]
    with clyde.dask.local_client(workers=args.workers) as client:
        for name in args.models.split(","):
            model = MODELS[name]
            values = np.linspace(*model["values"], args.points)
            r, r_cpu = min(one_by_one(model, values) for _ in range(3))
            swept = min(threaded(model, values, args.workers) for _ in range(3))
            on_dask(client, model, values[:4 * args.workers], 1)  # load it on every worker
            latency = min(on_dask(client, model, values[:1], 1)[0] for _ in range(5))
            measured = {b: on_dask(client, model, values, b) for b in batches}
            times = {b: measured[b][0] for b in batches}
            # T W / N = (r' + c W / N) + o / b; and the same of the CPU time
            # (without W: it adds up over the processes), which a loaded
            # machine changes less than the wall time.
            a = np.column_stack([np.ones(len(batches)), 1.0 / np.array(batches)])
            y = np.array([times[b] for b in batches]) * args.workers / args.points
            (intercept, overhead), *_ = np.linalg.lstsq(a, y, rcond=None)
            y = np.array([measured[b][1] for b in batches]) / args.points
            (cpu_intercept, cpu_overhead), *_ = np.linalg.lstsq(a, y, rcond=None)
            print(f"{name}: {args.points} runs; one by one in-process {r * 1e6:.0f} us/run"
                  f" ({1 / r:.0f} runs/s), CPU {r_cpu * 1e6:.0f} us/run;"
                  f" sweep on {args.workers} threads in-process {swept * 1e6:.0f} us/run"
                  f" ({1 / swept:.0f} runs/s)")
            for b in batches:
                print(f"  batch {b:4d}: {times[b]:.3f} s, {args.points / times[b]:.0f} runs/s,"
                      f" {args.points / times[b] * r:.2f} x one by one;"
                      f" CPU {measured[b][1] / args.points * 1e6:.0f} us/run")
            print(f"  fit: a task's overhead {overhead * 1e3:.2f} ms; a run on a worker with"
                  f" the sweep's fixed cost shared {intercept * 1e6:.0f} us;"
                  f" a one-point sweep {latency * 1e3:.1f} ms")
            print(f"  CPU fit: a task {cpu_overhead * 1e3:.2f} ms,"
                  f" a run {cpu_intercept * 1e6:.0f} us"
                  f" (in-process {r_cpu * 1e6:.0f} us)")
            sys.stdout.flush()


if __name__ == "__main__":
    main()

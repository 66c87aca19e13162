"""Sweep throughput on a Dask LocalCluster against the same runs made one by
one in this process, and the per-task overhead (docs/python.md, "Choosing
the batch size"). Not a test: figures, to be read.

    PYTHONPATH=build/python CLYDE_PATH=scripts/thesis:tests/e2e/cases \\
        /usr/bin/python3 tests/python/bench_dask.py [--workers 2] [--points 512]

For each model, times N runs one by one in one Session (r: seconds per
run), then sweeps of the same N points on the cluster at several batch
sizes b (after one sweep that loads the model on every worker). With W
workers, a sweep takes about T(b) = N/W (r' + o/b): r' a run on a worker,
o a task's overhead beyond its runs; a least-squares fit of T W / N
against 1/b gives both."""
import argparse
import os
import sys
import time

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
    start = time.perf_counter()
    for v in values:
        s.par(**{model["name"]: v})
        r = s.simu(*model["simu"])
        [r[n][-1] for n in model["outputs"]]
    return (time.perf_counter() - start) / len(values)


def on_dask(client, model, values, batch):
    start = time.perf_counter()
    r = clyde.dask.sweep(model["files"], {model["name"]: values}, model["outputs"], client,
                         simu=model["simu"], batch_size=batch)
    elapsed = time.perf_counter() - start
    assert r.ok.all(), r.errors
    return elapsed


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
            r = one_by_one(model, values)
            on_dask(client, model, values[:2 * args.workers], 1)  # load it on every worker
            times = {b: on_dask(client, model, values, b) for b in batches}
            # T W / N = r' + o / b
            a = np.column_stack([np.ones(len(batches)), 1.0 / np.array(batches)])
            y = np.array([times[b] for b in batches]) * args.workers / args.points
            (r_worker, overhead), *_ = np.linalg.lstsq(a, y, rcond=None)
            print(f"{name}: {args.points} runs; one by one in-process {r * 1e6:.0f} us/run"
                  f" ({1 / r:.0f} runs/s)")
            for b in batches:
                print(f"  batch {b:4d}: {times[b]:.3f} s, {args.points / times[b]:.0f} runs/s,"
                      f" {args.points / times[b] * r:.2f} x one by one")
            print(f"  fit: a run on a worker {r_worker * 1e6:.0f} us, a task's overhead"
                  f" {overhead * 1e3:.2f} ms")
            sys.stdout.flush()


if __name__ == "__main__":
    main()

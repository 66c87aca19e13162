"""What Session.clone() costs against loading the model again (docs/python.md,
"Clones"). Figures, to be read; CTest runs it briefly so that it keeps
working.

    PYTHONPATH=build/python /usr/bin/python3 tests/python/bench_clone.py [--repeat 200]

For each model: a load (a new Session, `syst` reading, parsing, checking
and compiling its files, and the settings), a clone of the loaded session,
and one run, each timed the best of --repeat times (the best, since the
machine's other load only ever adds), then the ratio load / clone; and a
run made on a fresh clone against the same run on the loaded session (what
a clone adds to a run). Exits 1 if a clone's run differs from the
original's, or if a clone costs as much as a load: then it is not avoiding
the parse and the compilation."""
import argparse
import os
import sys
import time

import numpy as np

import clyde

THESIS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "thesis")
E2E = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "e2e", "cases")

MODELS = {
    # The three-link arm of the thesis (section 3.3), its three listings
    # parsed and compiled to tapes, 2 s from theta2 = -1.5.
    "arm": dict(load="syst {0}/ThreeLinkSys.t {0}/MQValue.t {0}/ConnectingSys.t\n"
                     "init theta2: -1.5\nstore theta2\nerror 1e-8".format(THESIS),
                simu=(0, 2, 0.01), output="theta2"),
    # The same arm with MQValue as its native block (mq3): a clone copies it.
    "arm, mq3 block": dict(load="syst {0}/ThreeLinkSys.t MQValue=mq3 {0}/ConnectingSys.t\n"
                                "init theta2: -1.5\nstore theta2\nerror 1e-8".format(THESIS),
                           simu=(0, 2, 0.01), output="theta2"),
    # x' = -k x: a model of one statement, so that a load is nearly all
    # the fixed cost of reading a file.
    "decay": dict(load="syst {0}/decay.t\nstore x".format(E2E), simu=(0, 1, 0.1), output="x"),
}


def best(f, repeat):
    """The least wall time of `repeat` calls of f, in seconds, and f's last result."""
    t, out = float("inf"), None
    for _ in range(repeat):
        start = time.perf_counter()
        out = f()
        t = min(t, time.perf_counter() - start)
    return t, out


def load(model):
    s = clyde.Session()
    s.run(model["load"])
    return s


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=200)
    args = parser.parse_args()
    status = 0
    print(f"best of {args.repeat}; load: Session() and the commands that load and set the model")
    print(f"{'model':16} {'load':>10} {'clone':>10} {'load/clone':>10} {'run':>10}"
          f" {'clone+run':>10}")
    for name, model in MODELS.items():
        t_load, s = best(lambda: load(model), args.repeat)
        t_clone, c = best(s.clone, args.repeat)
        t_run, r = best(lambda: s.simu(*model["simu"]), args.repeat)
        t_clone_run, rc = best(lambda: s.clone().simu(*model["simu"]), args.repeat)
        if not (np.array_equal(r[model["output"]], rc[model["output"]]) and
                np.array_equal(r[model["output"]], c.simu(*model["simu"])[model["output"]])):
            print(f"{name}: a clone's run differs from the original's")
            status = 1
        if t_clone >= t_load:
            print(f"{name}: a clone ({t_clone * 1e6:.0f} us) costs as much as a load "
                  f"({t_load * 1e6:.0f} us)")
            status = 1
        print(f"{name:16} {t_load * 1e6:8.0f}us {t_clone * 1e6:8.1f}us {t_load / t_clone:10.0f}"
              f" {t_run * 1e6:8.0f}us {t_clone_run * 1e6:8.0f}us")
    sys.exit(status)


if __name__ == "__main__":
    main()

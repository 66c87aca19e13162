"""clyde.dask.sweep on a LocalCluster of 2 worker processes, shared by the
tests (its start takes seconds). Run by CTest with Debian's /usr/bin/python3
as a script: PYTHONPATH is the build tree's python folder, CLYDE_PATH this
folder and the end-to-end cases (decay.t: x' = -k x, k = 2, x(0) = 1;
blowup.t: x' = x^2, x(0) = 1). Exits 77 (CTest's SKIP_RETURN_CODE) when Dask
cannot be imported."""
import multiprocessing
import os
import signal
import sys
import tempfile
import unittest

try:
    import distributed
except ImportError as e:
    print(f"skipped: Dask cannot be imported ({e}); install Debian's python3-distributed",
          file=sys.stderr)
    sys.exit(77)

import numpy as np

import clyde
import clyde.dask

HERE = os.path.dirname(os.path.abspath(__file__))
client = None


def setUpModule():
    global client
    client = clyde.dask.local_client(workers=2)


def tearDownModule():
    client.close()


def one_by_one(files, grid, outputs, trajectories, simu, commands=""):
    """The sweep's runs made one by one in a plain Session, in grid order:
    final values, trajectories and errors as sweep() would return them."""
    s = clyde.Session()
    s.run("syst " + " ".join(files))
    if commands:
        s.run(commands)
    final = {n: [] for n in outputs}
    runs, errors = {n: [] for n in trajectories}, []
    for i in range(len(next(iter(grid.values())))):
        for name, values in grid.items():
            set_ = s.init if name == "x" else s.par
            set_(**{name: values[i]})
        try:
            r, error = s.simu(*simu), None
        except clyde.SimulationError as e:
            r, error = e.run, e.run.failure
        errors.append(error)
        for n in outputs:
            final[n].append(np.nan if error else r[n][-1])
        for n in trajectories:
            runs[n].append(np.array(r[n]))
    return final, runs, errors


def listening_addresses(pids):
    """The (host, port) of every TCP socket the processes `pids` listen on,
    from /proc (Linux): IPv4 hosts as dotted quads, IPv6 ones as hex."""
    inodes = set()
    for pid in pids:
        fds = f"/proc/{pid}/fd"
        for fd in os.listdir(fds):
            try:
                target = os.readlink(os.path.join(fds, fd))
            except OSError:
                continue
            if target.startswith("socket:["):
                inodes.add(target[8:-1])
    found = set()
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        with open(table) as f:
            next(f)
            for line in f:
                fields = line.split()
                local, state, inode = fields[1], fields[3], fields[9]
                if state != "0A" or inode not in inodes:  # 0A: LISTEN
                    continue
                host, port = local.split(":")
                if len(host) == 8:
                    host = ".".join(str(int(host[i:i + 2], 16)) for i in (6, 4, 2, 0))
                found.add((host, int(port, 16)))
    return found


def assert_bits_equal(test, a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    test.assertEqual(a.shape, b.shape)
    test.assertEqual(a.tobytes(), b.tobytes())


class SweepTest(unittest.TestCase):
    def test_product_varies_the_first_name_slowest(self):
        g = clyde.dask.product({"k": [1, 2], "x": [10, 20, 30]})
        np.testing.assert_array_equal(g["k"], [1, 1, 1, 2, 2, 2])
        np.testing.assert_array_equal(g["x"], [10, 20, 30, 10, 20, 30])

    def test_results_are_the_runs_one_by_one_bit_for_bit(self):
        grid = clyde.dask.product({"k": np.linspace(0.5, 3, 4), "x": [1.0, -2.0, 0.3]})
        r = clyde.dask.sweep("decay", grid, ["x", "dx"], client, simu=(0, 2, 0.05),
                             trajectories=["x"], commands="error 1e-9", batch_size=2)
        final, runs, errors = one_by_one(["decay"], grid, ["x", "dx"], ["x"], (0, 2, 0.05),
                                         "error 1e-9")
        self.assertEqual(len(r), 12)
        self.assertEqual(r.errors, errors)
        self.assertTrue(r.ok.all())
        assert_bits_equal(self, r.grid["k"], grid["k"])
        assert_bits_equal(self, r["x"], final["x"])
        assert_bits_equal(self, r.final["dx"], final["dx"])
        assert_bits_equal(self, r.trajectories["x"], np.stack(runs["x"]))
        self.assertEqual(r.trajectories["x"].shape, (12, 41))
        np.testing.assert_allclose(r.t, np.linspace(0, 2, 41), rtol=0, atol=1e-14)
        np.testing.assert_array_equal(r.t_reached, 2.0)
        # A worker loads a model once, whatever the number of its tasks (6 in all).
        loads = client.run(lambda: dict(clyde.dask._loads))
        self.assertEqual(len(loads), 2)
        self.assertEqual({n for w in loads.values() for n in w.values()}, {1})

    def test_a_model_of_several_files_with_qualified_names(self):
        # The thesis arm: three files shipped, a parameter named as at the prompt.
        thesis = os.path.join(HERE, "..", "..", "scripts", "thesis")
        files = [os.path.join(thesis, f)
                 for f in ("ThreeLinkSys.t", "MQValue.t", "ConnectingSys.t")]
        grid = {"m3[MQValue]": [5.0, 7.5, 10.0, 12.5, 15.0]}
        r = clyde.dask.sweep(files, grid, ["theta2", "theta3"], client, simu=(0, 1, 0.01),
                             batch_size=2)
        final, _, errors = one_by_one(files, grid, ["theta2", "theta3"], [], (0, 1, 0.01))
        self.assertEqual(r.errors, errors)
        assert_bits_equal(self, r["theta2"], final["theta2"])
        assert_bits_equal(self, r["theta3"], final["theta3"])
        self.assertEqual(len(set(r["theta2"])), 5)  # the mass changes the motion

    def test_a_failed_run_is_reported_for_its_point(self):
        # x = x0/(1 - x0 t) leaves every number at t = 1/x0: only x0 = 1 fails by t = 2.
        grid = {"x": [-1.0, 0.0, 0.25, 1.0, 0.4]}
        r = clyde.dask.sweep(["blowup"], grid, ["x"], client, simu=(0, 2, 0.01),
                             trajectories=["x"], batch_size=2)
        final, runs, errors = one_by_one(["blowup"], grid, ["x"], ["x"], (0, 2, 0.01))
        np.testing.assert_array_equal(r.ok, [True, True, True, False, True])
        self.assertIn("values stopped being finite at t = 1.0000", r.errors[3])
        self.assertEqual(r.errors, errors)
        assert_bits_equal(self, r["x"], final["x"])  # NaN for the failed point
        self.assertTrue(np.isnan(r["x"][3]))
        self.assertAlmostEqual(r["x"][2], 0.25 / (1 - 0.5), delta=1e-5)
        # The failed run's samples on the shared times (its last, at the
        # failure, just after t = 1, is not one), then NaN.
        self.assertEqual(r.t.shape, (201,))
        failed, kept = r.trajectories["x"][3], len(runs["x"][3]) - 1
        assert_bits_equal(self, failed[:kept], runs["x"][3][:kept])
        self.assertTrue(np.isnan(failed[kept:]).all())
        self.assertEqual(r.t[kept - 1], 1.0)
        self.assertGreater(r.t_reached[3], 1.0)
        self.assertLess(r.t_reached[3], 1.0 + 1e-6)
        assert_bits_equal(self, r.trajectories["x"][[0, 1, 2, 4]],
                          np.stack([runs["x"][i] for i in (0, 1, 2, 4)]))

    def test_a_worker_killed_mid_sweep_loses_no_point(self):
        grid = {"k": np.linspace(0.1, 4, 16)}
        with tempfile.TemporaryDirectory() as tmp:
            guard = os.path.join(tmp, "killed")
            client.register_worker_plugin(KillOnce(guard, batch=3), name="kill-once")
            try:
                r = clyde.dask.sweep("decay", grid, ["x"], client, simu=(0, 1),
                                     trajectories=["dx"], batch_size=2)
            finally:
                client.unregister_worker_plugin("kill-once")
            self.assertTrue(os.path.exists(guard), "no worker was killed")
            with open(guard) as f:
                killed = int(f.read())
        final, runs, errors = one_by_one(["decay"], grid, ["x"], ["dx"], (0, 1))
        self.assertEqual(r.errors, [None] * 16)
        assert_bits_equal(self, r["x"], final["x"])
        assert_bits_equal(self, r.trajectories["dx"], np.stack(runs["dx"]))
        # The nanny restarted the killed worker: two workers again, neither the killed one.
        client.wait_for_workers(2, timeout=60)
        pids = client.run(os.getpid)
        self.assertEqual(len(pids), 2)
        self.assertNotIn(killed, pids.values())

    def test_a_model_that_does_not_load_raises_naming_its_file(self):
        typo = os.path.join(HERE, "typo.t")
        with self.assertRaises(clyde.Error) as e:
            clyde.dask.sweep([typo], {"k": [1, 2]}, ["x"], client, simu=(0, 1))
        self.assertIn(typo + ":", str(e.exception))
        self.assertNotIn("clyde-sweep-", str(e.exception))  # not the workers' copy

    def test_an_unknown_name_raises(self):
        with self.assertRaises(clyde.Error) as e:
            clyde.dask.sweep("decay", {"kk": [1, 2]}, ["x"], client, simu=(0, 1))
        self.assertIn("no variable named 'kk' (did you mean 'k'?)", str(e.exception))
        with self.assertRaises(clyde.Error) as e:
            clyde.dask.sweep("decay", {"k": [1, 2]}, ["y"], client, simu=(0, 1))
        self.assertIn("'y'", str(e.exception))

    def test_without_a_client_it_starts_a_local_cluster_and_stops_it(self):
        before = {p.pid for p in multiprocessing.active_children()}  # the shared cluster's
        r = clyde.dask.sweep("decay", {"k": [1.0, 2.0]}, ["x"], simu=(0, 1), workers=1)
        final, _, _ = one_by_one(["decay"], {"k": [1.0, 2.0]}, ["x"], [], (0, 1))
        assert_bits_equal(self, r["x"], final["x"])
        # Its worker process is gone (the shared cluster's are still there).
        self.assertEqual({p.pid for p in multiprocessing.active_children()}, before)

    def test_the_local_cluster_listens_on_the_loopback_interface_only(self):
        pids = {os.getpid()} | set(client.run(os.getpid).values())
        addresses = listening_addresses(pids)
        self.assertGreaterEqual(len(addresses), 5)  # scheduler, nannies, workers
        self.assertEqual({host for host, _ in addresses}, {"127.0.0.1"})

    def test_grid_lengths_must_agree(self):
        with self.assertRaises(ValueError):
            clyde.dask.sweep("decay", {"k": [1, 2], "x": [1]}, ["x"], client, simu=(0, 1))


class KillOnce(distributed.WorkerPlugin):
    """Kills its worker's process (SIGKILL: no goodbye to the scheduler) when
    the sweep's task number `batch` starts there, once: the first to create
    `guard` does it, writing its pid there."""

    def __init__(self, guard, batch):
        self.guard, self.batch = guard, batch

    def transition(self, key, start, finish, **kwargs):
        if finish != "executing" or not str(key).endswith(f"-{self.batch}"):
            return
        try:
            fd = os.open(self.guard, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
        except FileExistsError:
            return
        os.write(fd, str(os.getpid()).encode())
        os.close(fd)
        os.kill(os.getpid(), signal.SIGKILL)


if __name__ == "__main__":
    unittest.main(verbosity=2)

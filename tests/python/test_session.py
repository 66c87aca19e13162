"""The clyde Python module (docs/python.md), run by CTest with Debian's
/usr/bin/python3: PYTHONPATH is the build tree's python folder and
CLYDE_PATH the end-to-end cases (decay.t: x' = -k x, k = 2, x(0) = 1)."""
import math
import os
import tempfile
import threading
import unittest

import numpy as np

import clyde


class SessionTest(unittest.TestCase):
    def setUp(self):
        self.s = clyde.Session()
        self.s.run("syst decay")

    def test_simu_returns_the_run_as_arrays(self):
        r = self.s.simu(0, 1, 0.1)
        self.assertEqual(len(r), 11)
        self.assertEqual(r.names, ["x", "dx"])  # the default store: states, derivatives
        np.testing.assert_allclose(r.t, np.linspace(0, 1, 11), rtol=0, atol=1e-15)
        np.testing.assert_allclose(r["x"], np.exp(-2 * r.t), rtol=1e-5)

    def test_columns_are_views_of_the_stored_samples(self):
        self.s.run("store x dx")
        r = self.s.simu(0, 1, 0.5)
        x, dx = r["x"], r["dx"]
        self.assertFalse(x.flags.writeable)
        self.assertFalse(x.flags.owndata)
        self.assertEqual(x.strides, (2 * 8,))  # every stored column shares one buffer
        np.testing.assert_array_equal(dx, -2 * x)
        del r  # the arrays keep the run alive
        self.assertEqual(float(x[0]), 1.0)

    def test_par_and_init_are_the_commands(self):
        self.s.par(k=0.5)
        self.s.init(x=3.0)
        r = self.s.simu(0, 2)
        self.assertEqual(len(r), 1001)
        self.assertAlmostEqual(float(r["x"][-1]), 3 * math.exp(-1), delta=1e-5)
        self.assertEqual(self.s.run("disp k"), "k = 0.5\n")

    def test_run_returns_what_the_commands_print(self):
        self.assertEqual(self.s.run("let a = 2\nwrite $a"), "2\n")

    def test_a_failed_command_raises_with_its_place(self):
        with self.assertRaises(clyde.Error) as e:
            self.s.run("par kk 1")
        self.assertIn("<python>:1:5: error: ", str(e.exception))
        self.assertIn("kk", str(e.exception))
        # The session survives it.
        self.assertEqual(len(self.s.simu(0, 1, 0.5)), 3)

    def test_a_missing_column_names_the_stored_ones(self):
        r = self.s.simu(0, 1, 0.5)
        with self.assertRaises(clyde.Error) as e:
            r["v"]
        self.assertIn("it stored x", str(e.exception))

    def test_a_failed_run_keeps_its_results(self):
        self.s.run("syst blowup")
        with self.assertRaises(clyde.SimulationError) as e:
            self.s.simu(0, 2, 0.01)
        self.assertIsInstance(e.exception, clyde.Error)
        self.assertIn("values stopped being finite at t = 1.0000", str(e.exception))
        r = e.exception.run
        self.assertIn("values stopped being finite", r.failure)
        self.assertEqual(r.number, self.s.latest.number)
        self.assertLess(r.t_reached, 2)
        self.assertGreater(len(r), 1)

    def test_sessions_in_threads_run_in_parallel_and_agree(self):
        def one(k, out):
            s = clyde.Session()
            s.run("syst decay")
            s.par(k=k)
            out[k] = np.array(s.simu(0, 5, 0.001)["x"])
        serial, threaded = {}, {}
        for k in (1.0, 2.0, 3.0, 4.0):
            one(k, serial)
        threads = [threading.Thread(target=one, args=(k, threaded)) for k in serial]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for k in serial:
            np.testing.assert_array_equal(serial[k], threaded[k])

    def test_a_sweep_gives_bit_for_bit_the_runs_made_one_by_one(self):
        # The prompt's sweep on two threads, its table read as arrays, against
        # par and simu point by point; a grid of a parameter and a state.
        self.s.run("error 1e-10")
        self.s.run("sweep k 1 3 5 x 0.5 1 3 -> x simu 0 2 0.01 jobs 2")
        table = self.s.latest
        self.assertEqual(table.names, ["k", "x", "x_end", "x_min", "x_max"])
        self.assertEqual(len(table), 15)
        for i, (k, x0) in enumerate(zip(table["k"], table["x"])):
            self.s.par(k=float(k))
            self.s.init(x=float(x0))
            r = self.s.simu(0, 2, 0.01)
            self.assertEqual(r["x"][-1], table["x_end"][i])
            self.assertEqual(r["x"].min(), table["x_min"][i])
        np.testing.assert_array_equal(table["k"], np.repeat(np.linspace(1, 3, 5), 3))


# The thesis three-link arm (scripts/thesis): the listings ThreeLinkSys and
# ConnectingSys parsed, MQValue as its native block (whose runs derive state
# of their own, so that clones sharing it would show).
THESIS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "thesis")
ARM = "syst {0}/ThreeLinkSys.t MQValue=mq3 {0}/ConnectingSys.t".format(THESIS)


class CloneTest(unittest.TestCase):
    def test_nothing_loaded_raises(self):
        with self.assertRaises(clyde.Error) as e:
            clyde.Session().clone()
        self.assertIn("nothing to clone: no system is loaded (load one with syst first)",
                      str(e.exception))

    def test_a_clone_runs_the_model_loaded_not_the_file_as_it_is_now(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "grow.t")
            with open(path, "w") as f:
                f.write("CONTINUOUS SYSTEM grow\nSTATE x\nDER dx\ndx = -k*x\nk: 2\nx: 1\nEND\n")
            s = clyde.Session()
            s.run("syst " + path)
            loaded = np.array(s.simu(0, 1, 0.1)["x"])
            with open(path, "w") as f:
                f.write("CONTINUOUS SYSTEM grow\nSTATE x\nDER dx\ndx = k*x\nk: 5\nx: 1\nEND\n")
            c = s.clone()
            np.testing.assert_array_equal(c.simu(0, 1, 0.1)["x"], loaded)
            # Loading again reads the file as it is now.
            fresh = clyde.Session()
            fresh.run("syst " + path)
            self.assertGreater(float(fresh.simu(0, 1, 0.1)["x"][-1]), 100)

    def test_settings_carry_over_runs_do_not(self):
        s = clyde.Session()
        s.run("syst decay\nstore x\nerror 1e-9\nlet n = 3\nMACRO go t_end\nsimu 0 t_end\nEND")
        s.par(k=0.5)
        s.init(x=2.0)
        first = s.simu(0, 1)
        c = s.clone()
        self.assertIsNone(c.latest)
        self.assertEqual(c.run("disp k x\nwrite $n"), "k = 0.5\nx = 2\n3\n")
        c.run("go 1")  # the macro, and its run numbered 1 in the clone
        r = c.latest
        self.assertEqual((r.number, r.names), (1, ["x"]))
        np.testing.assert_array_equal(r["x"], first["x"])
        np.testing.assert_array_equal(r.t, first.t)

    def test_a_parameter_changed_in_a_clone_stays_there(self):
        s = clyde.Session()
        s.run("syst decay")
        before = np.array(s.simu(0, 1)["x"])
        c = s.clone()
        c.par(k=4.0)
        c.init(x=3.0)
        c.run("algor rkf45")
        self.assertEqual(s.run("disp k"), "k = 2\n")  # and x(0) is still 1: the run below
        np.testing.assert_array_equal(s.simu(0, 1)["x"], before)
        self.assertAlmostEqual(float(c.simu(0, 1)["x"][-1]), 3 * math.exp(-4), delta=1e-5)
        # And the other way round.
        s.par(k=1.0)
        self.assertEqual(c.run("disp k"), "k = 4\n")

    def test_clones_in_threads_give_bit_for_bit_the_original_s_serial_runs(self):
        s = clyde.Session()
        s.run(ARM + "\ninit theta2: -1.5\nstore theta2 theta3\nerror 1e-8")
        masses = [0.5, 1.0, 2.0, 4.0, 8.0, 16.0]
        serial = {}
        for m in masses:
            s.par(m2=m)
            r = s.simu(0, 0.5, 0.01)
            serial[m] = (np.array(r["theta2"]), np.array(r["theta3"]))
        s.par(m2=1.0)
        clones = [s.clone() for _ in masses]
        threaded = {}

        def one(c, m):
            c.par(m2=m)
            r = c.simu(0, 0.5, 0.01)
            threaded[m] = (np.array(r["theta2"]), np.array(r["theta3"]))
        threads = [threading.Thread(target=one, args=(c, m)) for c, m in zip(clones, masses)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for m in masses:
            np.testing.assert_array_equal(threaded[m][0], serial[m][0], err_msg=f"m2 = {m}")
            np.testing.assert_array_equal(threaded[m][1], serial[m][1], err_msg=f"m2 = {m}")
        self.assertEqual(s.run("disp m2"), "m2 = 1\n")

    def test_one_session_shared_by_threads_runs_one_call_at_a_time(self):
        # Not the way to run in parallel (clones are), but not a race either.
        s = clyde.Session()
        s.run("syst decay\nstore x")
        alone = np.array(s.simu(0, 1, 0.01)["x"])
        out = []

        def one():
            for _ in range(20):
                out.append(np.array(s.simu(0, 1, 0.01)["x"]))
        threads = [threading.Thread(target=one) for _ in range(3)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(len(out), 60)
        for x in out:
            np.testing.assert_array_equal(x, alone)


if __name__ == "__main__":
    unittest.main()

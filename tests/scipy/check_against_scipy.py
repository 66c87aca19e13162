#!/usr/bin/python3
"""Cross-checks Clyde's linear analysis against scipy.signal on the three
systems of tests/interpreter/analysis/linear_systems.hpp: runs
three_systems.t through the clyde binary, then compares its poles and zeros
with scipy.signal's (ss2zpk; for the 2x2 system the finite generalised
eigenvalues of the Rosenbrock pencil by scipy.linalg.eig, LAPACK's QZ), its
Bode columns with scipy.signal.freqresp, and its step and impulse responses
with scipy.signal.step and impulse at the same times.

    check_against_scipy.py CLYDE SOURCE_DIR

Exits 77 (CTest's SKIP_RETURN_CODE) when scipy cannot be imported."""
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile

import warnings

try:
    import numpy as np
    import scipy.linalg
    import scipy.signal as signal
except ImportError as e:
    print(f"skipped: scipy cannot be imported ({e}); install Debian's python3-scipy", file=sys.stderr)
    sys.exit(77)

SYSTEMS = {
    "msd": (np.array([[0, 1], [-5, -2]]), np.array([[0], [1]]), np.array([[1, 0]]), np.array([[0]])),
    "plant": (np.array([[0, 1, 0], [0, 0, 1], [-12, -19, -8]]), np.array([[0], [0], [1]]),
              np.array([[2, 1, 0]]), np.array([[0]])),
    "mimo": (np.array([[-1, 0], [0, -2]]), np.eye(2), np.array([[1, 1], [0, 1]]),
             np.array([[0, 0], [0, 1]])),
}
REL = 1e-7  # the linearised systems come from a differenced (or AD) Jacobian

failures = []


def check(what, got, want, tol=REL):
    if not math.isclose(got, want, rel_tol=tol, abs_tol=tol):
        failures.append(f"{what}: clyde {got!r}, scipy {want!r}")


def parse_values(lines):
    """`re ± im j` lines (or a real number) to complex values, a pair as two."""
    out = []
    for line in lines:
        if line == "no finite zeros":
            continue
        if "±" in line:
            re_, im = line.replace(" j", "").split(" ± ")
            out += [complex(float(re_), float(im)), complex(float(re_), -float(im))]
        else:
            out.append(complex(float(line)))
    return sorted(out, key=lambda z: (abs(z), z.real, -z.imag))


def printed(stdout):
    """{('poles', 'msd'): [lines], ...} from the markers three_systems.t writes."""
    blocks, key = {}, None
    for line in stdout.splitlines():
        words = line.split()
        if len(words) == 2 and words[0] in ("poles", "zeros"):
            key = (words[0], words[1])
            blocks[key] = []
        elif key and not line.startswith(("linearize:", "run ")):
            blocks[key].append(line)
        else:
            key = None if line.startswith("run ") else key
    return blocks


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array([[float(x) for x in r] for r in rows[1:]])
    return {name: data[:, i] for i, name in enumerate(header)}


def compare_values(what, got, want):
    want = sorted(want, key=lambda z: (abs(z), z.real, -z.imag))
    if len(got) != len(want):
        failures.append(f"{what}: clyde {got}, scipy {want}")
        return
    for i, (g, w) in enumerate(zip(got, want)):
        check(f"{what}[{i}].real", g.real, w.real)
        check(f"{what}[{i}].imag", g.imag, w.imag)


def transmission_zeros(A, B, C, D):
    n, m = A.shape[0], B.shape[1]
    M = np.block([[A, B], [C, D]]).astype(float)
    N = np.zeros_like(M)
    N[:n, :n] = np.eye(n)
    w = scipy.linalg.eigvals(M, N)
    return [z for z in w if np.isfinite(z) and abs(z) < 1e10]


def main():
    # ss2tf of the 2x2 system's zero channel warns of a zero numerator.
    warnings.simplefilter("ignore")
    clyde, source = os.path.abspath(sys.argv[1]), sys.argv[2]
    work = tempfile.mkdtemp(prefix="clyde-scipy-")
    try:
        for f in ("three_systems.t", "plant.t"):
            shutil.copy(os.path.join(source, f), work)
        # The mass-spring-damper is the end-to-end cases' own.
        shutil.copy(os.path.join(source, os.pardir, "e2e", "cases", "msd.t"), work)
        run = subprocess.run([clyde, "three_systems.t"], cwd=work, capture_output=True, text=True,
                             timeout=120)
        if run.returncode != 0:
            print(run.stdout, run.stderr, sep="\n", file=sys.stderr)
            return 1
        blocks = printed(run.stdout)
        for name, matrices in SYSTEMS.items():
            A, B, C, D = (np.asarray(M, dtype=float) for M in matrices)
            m, p = B.shape[1], C.shape[0]
            compare_values(f"{name} poles", parse_values(blocks[("poles", name)]), np.linalg.eigvals(A))
            if m == 1:
                zeros, _, _ = signal.ss2zpk(A, B, C, D)
                zeros = [z for z in zeros if np.isfinite(z)]
            else:
                zeros = transmission_zeros(A, B, C, D)
            compare_values(f"{name} zeros", parse_values(blocks[("zeros", name)]), zeros)

            bode = read_csv(os.path.join(work, f"{name}_bode.csv"))
            w = bode["omega"]
            step = read_csv(os.path.join(work, f"{name}_step.csv"))
            impulse = read_csv(os.path.join(work, f"{name}_impulse.csv"))
            t = step["t"]
            for j in range(m):
                # ss2tf gives every output's numerator over the common denominator.
                num, den = signal.ss2tf(A, B, C, D, input=j)
                for i in range(p):
                    suffix = "" if m == p == 1 else f"_y{i + 1}_u{j + 1}"
                    channel = "x" if name == "msd" else "y" if name == "plant" else f"y{i + 1}_u{j + 1}"
                    g = np.polyval(num[i], 1j * w) / np.polyval(den, 1j * w)
                    for k in range(len(w)):
                        check(f"{name} real{suffix} at omega {w[k]}", bode["real" + suffix][k], g[k].real)
                        check(f"{name} imaginary{suffix} at omega {w[k]}", bode["imaginary" + suffix][k], g[k].imag)
                        check(f"{name} magnitude{suffix} at omega {w[k]}", bode["magnitude" + suffix][k], abs(g[k]))
                        # The phase is unwrapped: compare modulo 360 (an exact zero has none).
                        if g[k] == 0:
                            if not math.isnan(bode["phase" + suffix][k]):
                                failures.append(f"{name} phase{suffix} of 0 at omega {w[k]}: not NaN")
                            continue
                        d = (bode["phase" + suffix][k] - math.degrees(np.angle(g[k])) + 180) % 360 - 180
                        check(f"{name} phase{suffix} at omega {w[k]} (mod 360)", d, 0.0, 1e-6)
                    siso = (A, B[:, [j]], C[[i], :], D[[i]][:, [j]])
                    _, ys = signal.step(siso, T=t)
                    _, yi = signal.impulse(siso, T=t)
                    for k in range(0, len(t), 25):
                        check(f"{name} step {channel} at t {t[k]}", step[channel][k], ys[k], 1e-6)
                        # (the impulse D delta(t) is in neither)
                        check(f"{name} impulse {channel} at t {t[k]}", impulse[channel][k], yi[k], 1e-6)
        if failures:
            print("\n".join(failures[:40]), file=sys.stderr)
            print(f"{len(failures)} differences from scipy.signal", file=sys.stderr)
            return 1
        print(f"clyde agrees with scipy {scipy.__version__}: poles, zeros, freqresp, step, impulse "
              f"of {', '.join(SYSTEMS)}")
        return 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

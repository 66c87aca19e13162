#!/usr/bin/python3
"""dyngen against SymPy's sympy.physics.mechanics (issue 12, section 3).

For 2..6 links, the arms of tests/bench/dyngen_bench.cpp (every entry a
name: twists alternating pi/2 and 0, the last joint prismatic from three
links on, centres (cx, cy, 0) and diagonal inertias in each link's frame,
gravity 0 0 -g): SymPy derives M and Q by Kane's method (KanesMethod, with
u = q'), each size in its own process under a time limit, and then expands
them. dyngen's times are dyngen_bench's NewtonEuler (derivation to expanded
polynomials, multiple-angle form and text of every entry; the fastest of
three runs). Processor time in both.

Two SymPy times: raw, kanes_equations and the mass matrix and forcing it
returns, unsimplified (nested products, which cost nothing to simplify
because nothing is); expanded, raw plus sympy.expand of every entry, the
canonical polynomial form dyngen's derivation also reaches before it
rewrites it in multiple angles. The target (dyngen at least MIN_RATIO
times faster) is checked on the raw time, the harder of the two (the
expanded one is longer still). A size SymPy does not finish within the
limit counts as above it.

Then, for every size SymPy derived, its M and Q against dyngen's text
(`clyde dyngen TABLE`, parsed by SymPy) at a random state and random
parameters, evaluated to 30 digits: an independent cross-check of the
derivation (relative to the largest entry, 1e-9).

    dyngen_against_sympy.py CLYDE DYNGEN_BENCH [SECONDS_PER_SIZE [MIN_RATIO
                            [LARGEST [LARGEST_EXPANDED]]]]

LARGEST is the largest chain (6 by default); LARGEST_EXPANDED the largest
that is also expanded (LARGEST by default): the expanded time is reported,
never checked, and expanding six links costs SymPy more than half a minute,
so the test leaves it to a run by hand.

Exits 1 on a failure, 77 (CTest's SKIP_RETURN_CODE) when SymPy cannot be
imported."""
import json
import multiprocessing
import os
import random
import subprocess
import sys
import tempfile
import time

try:
    import sympy
    import sympy.physics.mechanics as me
except ImportError as e:
    print(f"skipped: SymPy cannot be imported ({e}); install Debian's python3-sympy", file=sys.stderr)
    sys.exit(77)

SIZES = range(2, 7)


def table(n):
    """dyngen_bench.cpp's table(n), as text."""
    lines = ["gravity 0 0 -g"]
    for i in range(1, n + 1):
        k = str(i)
        p = n >= 3 and i == n
        lines.append(" ".join([
            "P" if p else "R", "a" + k, "pi/2" if i % 2 else "0", "0" if p else "d" + k, "0",
            "m" + k, "cx" + k, "cy" + k, "0", "Ix" + k, "Iy" + k, "Iz" + k]))
    return "\n".join(lines) + "\n"


def derive(n):
    """M and Q of table(n) by KanesMethod; the symbols q_i, u_i (= q'_i)."""
    S = sympy.symbols
    g = S("g")
    q = me.dynamicsymbols(" ".join(f"q{i}" for i in range(1, n + 1)))
    u = me.dynamicsymbols(" ".join(f"u{i}" for i in range(1, n + 1)))
    q = list(q) if n > 1 else [q]
    u = list(u) if n > 1 else [u]
    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    frame, origin = N, O
    bodies, loads = [], []
    for i in range(1, n + 1):
        k = str(i)
        prismatic = n >= 3 and i == n
        a, m, cx, cy = S("a" + k), S("m" + k), S("cx" + k), S("cy" + k)
        Ix, Iy, Iz = S("Ix" + k), S("Iy" + k), S("Iz" + k)
        alpha = sympy.pi / 2 if i % 2 else 0
        # Standard Denavit-Hartenberg: Rot_z(theta + q) Trans_z(d) Trans_x(a) Rot_x(alpha).
        turned = frame.orientnew("R" + k, "Axis", (0 if prismatic else q[i - 1], frame.z))
        link = turned.orientnew("F" + k, "Axis", (alpha, turned.x)) if alpha != 0 else turned
        d = q[i - 1] if prismatic else S("d" + k)
        end = origin.locatenew("O" + k, d * frame.z + a * turned.x)
        end.set_vel(frame, (d * frame.z + a * turned.x).dt(frame))
        end.v1pt_theory(origin, N, frame)
        centre = end.locatenew("G" + k, cx * link.x + cy * link.y)
        centre.v2pt_theory(end, N, link)
        inertia = me.inertia(link, Ix, Iy, Iz)
        bodies.append(me.RigidBody("B" + k, centre, link, m, (inertia, centre)))
        loads.append((centre, -m * g * N.z))
        frame, origin = link, end
    kane = me.KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=[qi.diff() - ui for qi, ui in zip(q, u)])
    kane.kanes_equations(bodies, loads)
    return q, u, kane.mass_matrix, -kane.forcing


def timed_derivation(n, expand, queue):
    start = time.process_time()
    q, u, M, Q = derive(n)
    seconds = time.process_time() - start
    # The entries as text, with q_i(t), u_i(t) renamed q_i, qd_i, to compare
    # in the parent.
    names = {qi: sympy.Symbol(f"q{i + 1}") for i, qi in enumerate(q)}
    names.update({ui: sympy.Symbol(f"qd{i + 1}") for i, ui in enumerate(u)})
    entries = list(M.subs(names)) + list(Q.subs(names))
    queue.put((seconds, [str(e) for e in entries]))
    if not expand:
        return
    # Then expanded, the form of dyngen's derivation before its
    # multiple-angle form: the time it adds and the operation count.
    start = time.process_time()
    expanded = [sympy.expand(e) for e in entries]
    added = time.process_time() - start
    queue.put((seconds + added, sum(sympy.count_ops(e) for e in expanded)))


def sympy_run(n, limit, expand):
    """((seconds, entries) of the derivation, (seconds, ops) expanded), each
    None when it did not finish within `limit` seconds of the start (the
    second also when not `expand`)."""
    queue = multiprocessing.Queue()
    wanted = 2 if expand else 1
    p = multiprocessing.Process(target=timed_derivation, args=(n, expand, queue))
    p.start()
    deadline = time.monotonic() + limit
    results = []
    # Read while waiting (a child's large result blocks it until read); stop
    # at the deadline, with both results, or when the child died.
    while len(results) < wanted and time.monotonic() < deadline:
        try:
            results.append(queue.get(timeout=1))
        except Exception:
            if not p.is_alive() and queue.empty():
                break
    p.join(1)
    if p.is_alive():
        p.kill()
        p.join()
    results += [None] * (2 - len(results))
    return results


def dyngen_times(bench):
    """{n: (seconds, ops)} of dyngen_bench's Newton-Euler, the fastest of three."""
    out = subprocess.run([bench, "--benchmark_filter=^NewtonEuler/", "--benchmark_repetitions=3",
                          "--benchmark_format=json"], capture_output=True, text=True, check=True).stdout
    best = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") != "iteration" or not b["name"].startswith("NewtonEuler/"):
            continue
        n = int(b["name"].split("/")[1])
        scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b.get("time_unit", "ns")]
        seconds = b["cpu_time"] * scale
        if n not in best or seconds < best[n][0]:
            best[n] = (seconds, int(b["ops"]))
    return best


def dyngen_entries(clyde, n, directory):
    path = os.path.join(directory, f"arm{n}.dh")
    with open(path, "w") as f:
        f.write(table(n))
    text = subprocess.run([clyde, "dyngen", path], capture_output=True, text=True, check=True).stdout
    M, Q = {}, {}
    for line in text.splitlines():
        name, _, value = line.partition(" = ")
        e = sympy.sympify(value.replace("^", "**"))
        if name.startswith("M("):
            i, j = (int(x) for x in name[2:-1].split(","))
            M[(i, j)] = e
        elif name.startswith("Q("):
            Q[int(name[2:-1])] = e
    return M, Q


def agree(n, entries, dyn_m, dyn_q, rng):
    """The largest relative difference of M and Q at one random point."""
    point = {}
    sym_m, sym_q = entries[:n * n], entries[n * n:]
    exprs = [sympy.sympify(e) for e in entries] + list(dyn_m.values()) + list(dyn_q.values())
    for s in set().union(*(e.free_symbols for e in exprs)):
        point[s] = sympy.Float(rng.uniform(-1.5, 1.5) if s.name[0] in "q" else rng.uniform(0.2, 2.0), 30)
    worst, scale = 0.0, 1.0
    pairs = []
    for i in range(n):
        for j in range(n):
            pairs.append((sympy.sympify(sym_m[i * n + j]), dyn_m[(i + 1, j + 1)]))
        pairs.append((sympy.sympify(sym_q[i]), dyn_q[i + 1]))
    values = [(float(a.evalf(30, subs=point)), float(b.evalf(30, subs=point))) for a, b in pairs]
    scale = max(1.0, max(abs(b) for _, b in values))
    worst = max(abs(a - b) for a, b in values) / scale
    return worst


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    clyde, bench = sys.argv[1], sys.argv[2]
    limit = float(sys.argv[3]) if len(sys.argv) > 3 else 120.0
    min_ratio = float(sys.argv[4]) if len(sys.argv) > 4 else 10.0
    # The largest chain (6 by default).
    largest = int(sys.argv[5]) if len(sys.argv) > 5 else SIZES[-1]
    largest_expanded = int(sys.argv[6]) if len(sys.argv) > 6 else largest
    mine = dyngen_times(bench)
    rng = random.Random(12)
    failures = []
    print(f"SymPy {sympy.__version__} (KanesMethod) against dyngen (Newton-Euler, derivation, "
          f"multiple-angle form and text); processor time, limit {limit:g} s a size;")
    print("raw: SymPy's derivation unsimplified; expanded: and expanded, as dyngen's polynomials "
          "are; ops: operation count (SymPy expanded, dyngen as written)")
    print(f"{'links':>5} {'dyngen ms':>10} {'SymPy raw ms':>13} {'ratio':>7} {'expanded ms':>12} "
          f"{'ratio':>7} {'dyngen ops':>11} {'SymPy ops':>10} {'M, Q agree':>11}")
    with tempfile.TemporaryDirectory() as directory:
        for n in range(SIZES[0], largest + 1):
            raw, expanded = sympy_run(n, limit, n <= largest_expanded)
            d, ops = mine[n]
            over = f"> {limit * 1e3:.0f}"
            cells = [f"{n:>5}", f"{d * 1e3:>10.1f}"]
            if raw is None:
                cells += [f"{over:>13}", f"{'> ' + format(limit / d, '.0f'):>7}"]
            else:
                cells += [f"{raw[0] * 1e3:>13.1f}", f"{raw[0] / d:>7.1f}"]
            if n > largest_expanded:
                cells += [f"{'not run':>12}", f"{'-':>7}", f"{ops:>11}", f"{'-':>10}"]
            elif expanded is None:
                cells += [f"{over:>12}", f"{'> ' + format(limit / d, '.0f'):>7}", f"{ops:>11}", f"{'-':>10}"]
            else:
                cells += [f"{expanded[0] * 1e3:>12.1f}", f"{expanded[0] / d:>7.1f}", f"{ops:>11}",
                          f"{expanded[1]:>10}"]
            if raw is None:
                cells.append(f"{'not run':>11}")
            else:
                dyn_m, dyn_q = dyngen_entries(clyde, n, directory)
                worst = agree(n, raw[1], dyn_m, dyn_q, rng)
                cells.append(f"{worst:>11.1e}")
                if worst > 1e-9:
                    failures.append(f"{n} links: SymPy's M and Q differ from dyngen's by {worst:.2e} (relative)")
            print(" ".join(cells), flush=True)
            # The target is on SymPy's raw time, its unsimplified Kane
            # equations: dyngen's time includes its expansion, multiple-angle
            # form and text, SymPy's nothing past the derivation.
            if raw is not None and raw[0] / d < min_ratio:
                failures.append(f"{n} links: dyngen only {raw[0] / d:.1f} times faster than SymPy's "
                                f"raw Kane equations (target {min_ratio:g})")
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

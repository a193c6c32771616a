"""Speed of rotormodes against what a user would otherwise run, all measured
in this one process on this machine, reported as ratios.

1. faer against LAPACK: the bare eigen-decomposition of one 30x30 state matrix.
2. One ``rotor.modes(...)`` call (N = 15, with shapes) against
   ``scipy.linalg.eig`` of the same-size matrix.
3. A 10,000-variant retention sweep (k_c and delta3 of paper Case I, N = 15,
   eigenvalues only) against numpy/scipy assembling the same state matrix and
   calling ``scipy.linalg.eig`` in a Python loop; results cross-checked.
4. A 100-speed Campbell diagram of the cantilevered Case I blade against
   pybmodes and against the paper's method written in numpy/scipy
   (benches/own_script.py) at equal accuracy: each at the smallest size that
   puts its first six frequencies within 1e-4 of a converged reference at
   every speed (ours: the enriched basis).
5. Thread scaling of the batch sweep.
6. 100-speed Campbell diagrams of the damped paper cases (Case I and Case
   III with their lag damper, unconed and coned 4 deg; enriched basis,
   N = 18): ours (tracked, with shapes) against the paper's method in
   numpy/scipy (benches/own_script.py, eigenvalues only, same modal matrices
   and root rows: results cross-checked) and against 100 bare
   ``scipy.linalg.eig`` calls of the state size; CPU time, both on one
   thread.

Every peer runs in its fastest configuration on this machine: each numpy /
scipy / pybmodes timing is taken with OpenBLAS on one thread and on its
default, and the faster is used; the script prints both and the choice. Ours
is reported on one and two threads (``threads=``: rayon over the speeds or
variants; faer itself runs sequentially, ``Par::Seq``).

Run: ``python benches/compare.py`` (about two minutes; ``--campbell`` runs
part 4 only, ``--damped`` part 6 only). Needs scipy, pybmodes and threadpoolctl.
"""

from __future__ import annotations

import math
import os
import sys
import tempfile
import time
import warnings

import numpy as np
import scipy.linalg

import rotormodes as rm
from rotormodes import _core

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests"))
sys.path.insert(0, os.path.dirname(__file__))

RPM = 286.0
OM = RPM * math.pi / 30


def best(f, repeat=5, number=1):
    """Best mean time (s) of ``number`` calls over ``repeat`` runs."""
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        for _ in range(number):
            f()
        times.append((time.perf_counter() - t) / number)
    return min(times)


def cpu(f, repeat=5):
    """Best process CPU time (s) of one call over ``repeat`` runs: on a
    shared machine it counts only this process's work (single-threaded
    code only; threads' time adds up)."""
    times = []
    for _ in range(repeat):
        t = time.process_time()
        f()
        times.append(time.process_time() - t)
    return min(times)


def load() -> str:
    """The machine's load average (1, 5, 15 min): timings on a shared
    machine are only comparable at similar load."""
    return "load average " + ", ".join(f"{x:.2f}" for x in os.getloadavg())


def blas_setting() -> str:
    """The BLAS libraries numpy/scipy use here, with their thread counts."""
    from threadpoolctl import threadpool_info

    libs = {(i["internal_api"], i.get("version"), i["num_threads"]) for i in threadpool_info()}
    return ", ".join(f"{api} {ver} ({n} threads)" for api, ver, n in sorted(libs, key=str))


def fastest(label, f, **kw):
    """The faster of ``best(f)`` with OpenBLAS on one thread and on its
    default; prints both. Returns (time, setting)."""
    from threadpoolctl import threadpool_limits

    default = best(f, **kw)
    with threadpool_limits(limits=1):
        one = best(f, **kw)
    choice = "1 BLAS thread" if one < default else "default BLAS threads"
    print(
        f"  [{label}: {one * 1e6:.1f} us on 1 BLAS thread, {default * 1e6:.1f} us on the "
        f"default; using {choice}]"
    )
    return min(one, default), choice


def row(label, ours, base, base_label):
    print(
        f"  {label:46} {ours * 1e6:12.1f} us   {base_label:34} {base * 1e6:12.1f} us"
        f"   ratio {base / ours:8.2f}x"
    )


# --- numpy/scipy reimplementation of paper Case I (what a user would write) ---
def case_i_numpy(blade_m, k_c, d3_deg, omega):
    """State matrix of Case I at one (k_c, delta3) in numpy, from the blade's
    modal matrices: the retention rows written out by hand."""
    p = rm.paper.TABLE1["I"]
    A, G, Ke, Ko = blade_m["A"], blade_m["G"], blade_m["K_e"], blade_m["K_omega"]
    n = A.shape[0]
    nv = nw = 6
    idx = [0, 1, nv, nv + 1, nv + nw]
    K5 = np.diag([p["k_y"], p["k_xi"], p["k_z"], p["k_beta"], p["k_theta"]])
    x = p["e_theta"] * math.tan(math.radians(d3_deg))
    for g, k in (
        ([0, 0, 1, x, p["e_theta"]], k_c),
        ([1, -p["e"], 0, 0, p["h"]], p["k_sxi"]),
        ([0, 0, 1, -p["e"], 0], p["k_sbeta"]),
    ):
        g = np.array(g, float)
        K5 += k * np.outer(g, g)
    C5 = np.zeros((5, 5))
    C5[1, 1] = p["c_xi"] * p["eps_xi"] ** 2
    C = Ke + omega**2 * Ko
    B = omega * G
    C[np.ix_(idx, idx)] += K5
    B[np.ix_(idx, idx)] += C5
    Ainv = np.linalg.inv(A)
    S = np.zeros((2 * n, 2 * n))
    S[:n, :n] = -Ainv @ B
    S[:n, n:] = -Ainv @ C
    S[n:, :n] = np.eye(n)
    return S


def oscillatory(lam, k):
    lam = lam[lam.imag > 1e-9 * np.abs(lam)]
    return np.sort(np.abs(lam))[:k]


def main():
    print(
        f"rotormodes {rm.__version__}; numpy {np.__version__}, scipy {scipy.__version__}; "
        f"{os.cpu_count()} cores; BLAS: {blas_setting()}; {load()}"
    )
    if "--campbell" in sys.argv[1:]:
        campbell_vs_pybmodes()
        return
    if "--damped" in sys.argv[1:]:
        damped_campbell()
        return
    rotor = rm.paper.case("I")
    rotor.modes(rpm=RPM)

    print("\n1-2. one solve, N = 15 (30x30 state matrix)")
    bm = rotor.blade.matrices()
    S = case_i_numpy(bm, 0.1749e7, 0.0, OM)
    t_lapack, _ = fastest("scipy.linalg.eig", lambda: scipy.linalg.eig(S), repeat=7, number=200)
    t_faer = best(lambda: _core._bench.faer_eig(S), repeat=7, number=200)
    row("faer bare eig (values + vectors)", t_faer, t_lapack, "scipy.linalg.eig (LAPACK)")
    t_modes = best(lambda: rotor.modes(rpm=RPM), repeat=7, number=200)
    row("rotor.modes(rpm) with shapes and names", t_modes, t_lapack, "scipy.linalg.eig (LAPACK)")
    und = rm.paper.case("I", c_xi=0.0)
    und.modes(rpm=RPM)
    t_und = best(lambda: und.modes(rpm=RPM), repeat=7, number=200)
    row("rotor.modes(rpm), undamped (symmetric path)", t_und, t_lapack, "scipy.linalg.eig (LAPACK)")

    print("\n3. 10,000-variant retention sweep (k_c x delta3), eigenvalues only")
    n = 10_000
    kc = np.geomspace(1e4, 1e8, n)
    d3 = np.linspace(-40.0, 40.0, n)
    ours = rotor.batch(RPM, {"k_c": kc, "delta3_deg": d3}, n_modes=6, threads=1)
    t_ours1 = best(
        lambda: rotor.batch(RPM, {"k_c": kc, "delta3_deg": d3}, n_modes=6, threads=1), repeat=3
    )
    t_ours = best(lambda: rotor.batch(RPM, {"k_c": kc, "delta3_deg": d3}, n_modes=6), repeat=3)
    m = 1000  # the Python loop on a tenth, scaled per variant
    picks = range(0, n, n // m)

    def loop():
        return [
            oscillatory(scipy.linalg.eig(case_i_numpy(bm, kc[i], d3[i], OM), right=False), 6)
            for i in picks
        ]

    ref = loop()
    t_numpy, _ = fastest("numpy/scipy loop", loop, repeat=2)
    t_numpy /= m
    err = max(np.max(np.abs(ours["frequency"][i * (n // m)] / r - 1)) for i, r in enumerate(ref))
    print(f"  cross-check: numpy/scipy and rotormodes agree to {err:.1e} (relative)")
    row("batch, 1 thread, per variant", t_ours1 / n, t_numpy, "numpy + scipy.linalg.eig loop")
    row(
        f"batch, {os.cpu_count()} threads, per variant",
        t_ours / n,
        t_numpy,
        "numpy + scipy.linalg.eig loop",
    )
    print(
        f"  10,000 variants: ours {t_ours:.3f} s ({t_ours1:.3f} s on 1 thread), "
        f"numpy/scipy loop {t_numpy * n:.2f} s"
    )
    print(f"\n5. thread scaling: 1 thread / all threads = {t_ours1 / t_ours:.2f}x")

    memory()
    campbell_vs_pybmodes()
    damped_campbell()


MEM_SCRIPT = """
import resource, sys, numpy as np, rotormodes as rm
n = int(sys.argv[1])
r = rm.paper.case("I")
out = r.batch(286.0, {"k_c": np.geomspace(1e4, 1e8, n), "delta3_deg": np.linspace(-40, 40, n)},
              n_modes=6)
print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)
"""


def memory():
    import subprocess

    peak = {}
    for n in (100, 10_000):
        p = subprocess.run(
            [sys.executable, "-c", MEM_SCRIPT, str(n)], capture_output=True, text=True, check=True
        )
        peak[n] = int(p.stdout.strip()) / 1024  # MiB (ru_maxrss is KiB on Linux)
    out = 10_000 * 6 * 2 * 8 / 2**20
    print(
        f"\n6. memory: peak RSS {peak[100]:.1f} MiB for 100 variants, {peak[10_000]:.1f} MiB for "
        f"10,000 (+{peak[10_000] - peak[100]:.1f} MiB; the output arrays are {out:.1f} MiB "
        "and the inputs 0.2 MiB)"
    )


def campbell_vs_pybmodes():
    print(
        "\n4. 100-speed Campbell diagram (0-400 rpm), cantilevered Case I blade, equal accuracy "
        "(first six frequencies within 1e-4 of a converged reference at every speed)"
    )
    import own_script

    blade = rm.paper.case("I").blade
    sec = {k: v.tolist() for k, v in blade.sections.items()}
    props = {k: sec[k][0] for k in ("mass", "i_yy", "i_zz", "ei_flap", "ei_lag", "gj")}
    geom = {"radius": 6.096, "attachment": 1.6383}
    rpm = np.linspace(0.0, 400.0, 100)

    def ours_at(counts, basis):
        return rm.Rotor(rm.Blade.uniform(**geom, **props, modes=tuple(counts), basis=basis))

    ref = np.sort(ours_at((30, 30, 20), "cantilever").campbell(rpm, n_modes=6).frequency, axis=1)

    def err_of(f):
        return np.max(np.abs(np.sort(f, axis=1)[:, :6] / ref[:, :6] - 1))

    def smallest(ok, full=(30, 30, 20), low=(1, 1, 1)):
        """Unpitched and unconed, the three families are uncoupled: each
        family's smallest count with the others converged, then grown
        together until the whole passes."""
        counts = []
        for fam in range(3):
            for c in range(low[fam], full[fam] + 1):
                trial = list(full)
                trial[fam] = c
                if ok(trial):
                    counts.append(c)
                    break
        while not ok(counts):
            counts = [c + 1 for c in counts]
        return tuple(counts)

    def ours_ok(counts):
        f = ours_at(counts, "enriched").campbell(rpm, n_modes=6).frequency
        return err_of(f) <= 1e-4

    # Enriched shapes need two cantilever modes below them (lag, flap >= 3);
    # (10, 10, 5) is converged (n^-9) and stays well conditioned.
    n = smallest(ours_ok, full=(10, 10, 5), low=(3, 3, 1))
    r = ours_at(n, "enriched")
    e_ours = err_of(r.campbell(rpm, n_modes=6).frequency)
    from threadpoolctl import threadpool_limits

    # Ours uses no BLAS; OpenBLAS's idle threads (numpy's) only compete for
    # the cores, so ours is timed with them limited to one as well.
    with threadpool_limits(limits=1):
        t1 = best(lambda: r.campbell(rpm, n_modes=6, threads=1), repeat=15)
        t2 = best(lambda: r.campbell(rpm, n_modes=6, threads=2), repeat=15)
        c1 = cpu(lambda: r.campbell(rpm, n_modes=6, threads=1), repeat=15)
    print(
        f"  rotormodes, enriched basis, modes {n} (N = {r.blade.n_dof}): worst error {e_ours:.1e}"
    )
    print(
        f"  rotormodes timed with threads=1 and threads=2 (rayon over speeds; faer runs "
        f"sequentially): {t1 * 1e3:.2f} ms and {t2 * 1e3:.2f} ms"
    )

    p = {**props, **geom}

    # The own script is the paper's cantilever basis: its size is found with
    # rotormodes' cantilever basis (the same numbers, checked below), which
    # is faster to search with.
    def cantilever_ok(counts):
        return err_of(ours_at(counts, "cantilever").campbell(rpm, n_modes=6).frequency) <= 1e-4

    n_own = smallest(cantilever_ok)
    f_own = own_script.campbell(p, rpm, n_own)
    same = np.max(
        np.abs(
            f_own
            / np.sort(ours_at(n_own, "cantilever").campbell(rpm, n_modes=6).frequency, axis=1)[
                :, :6
            ]
            - 1
        )
    )
    print(
        f"  own numpy/scipy script (benches/own_script.py), cantilever modes {n_own} "
        f"(N = {sum(n_own)}): worst error {err_of(f_own):.1e}; equals rotormodes' cantilever "
        f"basis at the same size to {same:.1e}"
    )
    own = lambda: own_script.campbell(p, rpm, n_own)  # noqa: E731
    t_own, own_setting = fastest("own script", own, repeat=3)
    with threadpool_limits(limits=1):
        c_own = cpu(own, repeat=3)
    rows = [("own numpy/scipy script", t_own, own_setting, c_own)]

    try:
        from pybmodes.campbell import campbell_sweep
        from pybmodes.models import RotatingBlade
        from pybmodes_deck import write_deck
    except ImportError:
        print("  pybmodes not installed: skipped")
    else:
        tmp = tempfile.mkdtemp()

        def pyb(nel):
            bmi = write_deck(
                tmp,
                radius=6.096,
                hub_rad=1.6383,
                rpm=0.0,
                span_frac=[0.0, 1.0],
                twist_deg=[0.0, 0.0],
                mass=sec["mass"],
                flp_iner=sec["i_yy"],
                edge_iner=sec["i_zz"],
                flp_stff=sec["ei_flap"],
                edge_stff=sec["ei_lag"],
                tor_stff=sec["gj"],
                n_el=nel,
            )
            model = RotatingBlade(bmi)
            return lambda: campbell_sweep(model, rpm, n_blade_modes=8, track_by_mac=True)

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            for nel in (6, 8, 10, 13, 16, 20, 25, 30, 40, 50, 60):
                run = pyb(nel)
                f = np.asarray(run().frequencies)[:, :8] * 2 * np.pi
                e_pyb = err_of(f)
                if e_pyb <= 1e-4:
                    break
            t_pyb, setting = fastest(f"pybmodes at {nel} elements", run, repeat=3)
            with threadpool_limits(limits=1):
                c_pyb = cpu(run, repeat=3)
        print(f"  pybmodes {_version('pybmodes')} at {nel} elements: worst error {e_pyb:.1e}")
        rows.insert(0, (f"pybmodes campbell_sweep, {nel} elem.", t_pyb, setting, c_pyb))
    # Ours again after the peers: on a shared machine the load moves over
    # the minute the peers take, so each of our figures is the best of a
    # session before and one after them (each peer's is the best of its
    # repeats spread over that minute).
    with threadpool_limits(limits=1):
        t1b = best(lambda: r.campbell(rpm, n_modes=6, threads=1), repeat=15)
        t2b = best(lambda: r.campbell(rpm, n_modes=6, threads=2), repeat=15)
        c1b = cpu(lambda: r.campbell(rpm, n_modes=6, threads=1), repeat=15)
    print(
        f"  rotormodes again after the peers: {t1b * 1e3:.2f} ms (1 thread) and {t2b * 1e3:.2f} ms "
        f"(2 threads); using the best of both sessions"
    )
    t1, t2, c1 = min(t1, t1b), min(t2, t2b), min(c1, c1b)
    print(f"  ({load()})")
    for label, t, setting, c in rows:
        print(f"  {label} ({setting}): {t * 1e3:.1f} ms")
        row(f"rotormodes campbell {n}, 1 thread", t1, t, label)
        row(f"rotormodes campbell {n}, 2 threads", t2, t, label)
        print(
            f"  CPU time, both on one thread: ours {c1 * 1e3:.2f} ms, {label} {c * 1e3:.1f} ms, "
            f"ratio {c / c1:.1f}x"
        )


def damped_campbell():
    print(
        "\n6. 100-speed Campbell diagram (0-400 rpm) of the damped paper cases, enriched basis "
        "(5, 6, 2) (N = 18); CPU time on one thread (the script also on its default threads, "
        "wall time, the faster used)"
    )
    import own_script
    from threadpoolctl import threadpool_limits

    rpm = np.linspace(0.0, 400.0, 100)
    for name in ("I", "III"):
        case = rm.paper.case(name, modes=(5, 6, 2))
        r = rm.Rotor(case.blade.with_basis("enriched"), case.retention)
        p = rm.paper.TABLE1[name]
        c5 = np.zeros((5, 5))
        c5[1, 1] = p["c_xi"] * p["eps_xi"] ** 2
        for coning in (0.0, 4.0):
            # The root rows at each speed (a flexstrap's follow the tension,
            # which coning changes), taken from rotormodes outside the timing.
            at = r.with_operating(rpm=0.0, coning_deg=coning)
            k5s = [np.asarray(at.root_stiffness(x)) for x in rpm]
            m = dict(r.blade.matrices(0.0, coning))
            m["nv"], m["nw"] = r.blade.modes[0] + 2, r.blade.modes[1] + 2
            n = m["A"].shape[0]
            ours = r.campbell(rpm, n_modes=6, threads=1, coning_deg=coning)
            # Each tracked root against the nearest of the script's lowest ten
            # (a tracked curve need not stay among the six lowest).
            f_own, z_own = own_script.damped_campbell(m, k5s, c5, rpm, n_modes=10)
            near = np.argmin(np.abs(ours.frequency[:, :, None] - f_own[:, None, :]), axis=2)
            df = np.max(np.abs(ours.frequency / np.take_along_axis(f_own, near, axis=1) - 1))
            dz = np.max(np.abs(ours.damping_ratio - np.take_along_axis(z_own, near, axis=1)))
            rng = np.random.default_rng(0)
            s = rng.standard_normal((2 * n, 2 * n))
            with threadpool_limits(limits=1):
                t_ours = cpu(lambda: r.campbell(rpm, n_modes=6, threads=1, coning_deg=coning))  # noqa: B023
                t_own1 = cpu(lambda: own_script.damped_campbell(m, k5s, c5, rpm), repeat=3)  # noqa: B023
                t_eig = cpu(lambda: [scipy.linalg.eig(s) for _ in range(100)], repeat=3)  # noqa: B023
            # The script at its fastest: OpenBLAS on one thread (CPU time)
            # or on its default (wall time, its threads' work overlapping).
            t_own_default = best(lambda: own_script.damped_campbell(m, k5s, c5, rpm), repeat=3)  # noqa: B023
            t_own = min(t_own1, t_own_default)
            own_setting = "1 BLAS thread" if t_own1 <= t_own_default else "default BLAS threads"
            label = f"Case {name}, lag damper" + (f", coned {coning:g} deg" if coning else "")
            print(
                f"  {label}: ours {t_ours * 1e3:.2f} ms ({ours.refinements} refinements), "
                f"own numpy/scipy script {t_own * 1e3:.2f} ms ({own_setting}; 1 thread "
                f"{t_own1 * 1e3:.2f}, default {t_own_default * 1e3:.2f}), "
                f"100 bare scipy.linalg.eig ({2 * n}x{2 * n}) {t_eig * 1e3:.2f} ms; "
                f"ours / 100 eig = {t_ours / t_eig:.2f}, "
                f"own script / ours = {t_own / t_ours:.2f}x; agree to {df:.1e} (frequency), "
                f"{dz:.1e} (damping ratio)"
            )
    print(f"  ({load()})")


def _version(name):
    from importlib.metadata import version

    return version(name)


if __name__ == "__main__":
    main()

"""Cost of building a blade against its number of stations (section checks,
quadrature breaking at every station, shapes, tail integrals, modal
matrices): a tapered, twisted blade (paper Case I's radius, mass and
stiffnesses falling linearly by 4x root to tip) of 1,000 to 10,000 stations,
all timed in this process. Linear cost shows as a time per station that
stays flat (the 10,000-station build over the 1,000-station one about 10);
the target is the 10,000-station build under 0.5 s. The criterion group
``blade_build_stations`` in benches/solve.rs times the same builds in Rust.

Run: ``python benches/blade_build_bench.py``.
"""

from __future__ import annotations

import time

import numpy as np

import rotormodes as rm


def blade(n: int) -> rm.Blade:
    r, e = 6.096, 0.3
    span = np.linspace(0.0, r - e, n)
    taper = 1.0 - 0.75 * span / (r - e)
    return rm.Blade(
        radius=r,
        attachment=e,
        span=span,
        mass=14.34 * taper,
        i_yy=0.0084 * taper,
        i_zz=0.18 * taper,
        ei_flap=1.5e5 * taper,
        ei_lag=3.0e6 * taper,
        gj=1.0e5 * taper,
        twist_deg=-8.0 * taper,
    )


def best(f, repeat=3) -> tuple[float, float]:
    """The fastest of ``repeat`` runs: (wall time, this process's CPU time)."""
    runs = []
    for _ in range(repeat):
        t, c = time.perf_counter(), time.process_time()
        f()
        runs.append((time.perf_counter() - t, time.process_time() - c))
    return min(runs)


def main() -> None:
    blade(100)  # warm up
    base = None
    for n in (1_000, 2_000, 4_000, 8_000, 10_000):
        t, cpu = best(lambda n=n: blade(n).matrices(0.0, 0.0))
        base = base or cpu / 1_000
        print(
            f"{n:6d} stations: {t:6.3f} s wall, {cpu:6.3f} s CPU, {cpu / n * 1e6:5.1f} us CPU "
            f"a station ({cpu / n / base:4.2f}x the 1,000-station rate)"
        )


if __name__ == "__main__":
    main()

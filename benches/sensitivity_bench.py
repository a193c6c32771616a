"""Cost of the analytic design sensitivities (docs/theory.md §8): all
derivatives of one solve for 20 parameters against one ``rotor.modes``
call, paper Case I coned 2° at 286 rpm (gyroscopic and damped, N = 15), both
timed in this process (the sensitivities include their own solve; cheaper than three
extra solves, let alone the 40 of central differences); the target is a
ratio below 4: the derivatives cost less than three extra solves.

Run: ``python benches/sensitivity_bench.py``.
"""

from __future__ import annotations

import time

import rotormodes as rm

PARAMS = [
    "k_y",
    "k_z",
    "k_xi",
    "k_beta",
    "k_theta",
    "k_c",
    "e_theta",
    "delta3_deg",
    "pitch_link.hinge",
    "k_sxi",
    "lag_snubber.lever",
    "h",
    "lag_snubber.hinge",
    "k_sbeta",
    "flap_snubber.lever",
    "flap_snubber.hinge",
    "c_xi",
    "eps_xi",
    "rpm",
    "collective_deg",
]


def best(f, repeat=7, number=200):
    """The fastest of ``repeat`` means over ``number`` calls (s per call)."""
    out = []
    for _ in range(repeat):
        t = time.perf_counter()
        for _ in range(number):
            f()
        out.append((time.perf_counter() - t) / number)
    return min(out)


def main():
    rotor = rm.paper.case("I")
    op = dict(rpm=286.0, collective_deg=5.0, coning_deg=2.0)
    rotor.modes(**op)
    t_modes = best(lambda: rotor.modes(**op))
    t_sens = best(lambda: rotor.sensitivities(parameters=PARAMS, **op))
    print(f"rotor.modes (N = 15)                  {t_modes * 1e6:9.1f} us")
    print(f"rotor.sensitivities ({len(PARAMS)} parameters)  {t_sens * 1e6:9.1f} us")
    ratio = t_sens / t_modes
    print(f"ratio sensitivities / modes           {ratio:9.2f}x (target < 4)")
    print(f"derivatives alone, in solves          {ratio - 1:9.2f}  (target < 3)")


if __name__ == "__main__":
    main()

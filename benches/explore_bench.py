"""Response time of the design explorer (docs/explore.md): what one change
of a slider recomputes (``Explorer.compute``: the Campbell diagram over 17
speeds with 6 curves, the modes at the operating point, the achieved δ3/α2
and, when the retention or the operating collective or coning changed, the
divergence speed), and the same plus the page's update (the Bokeh sources
and the HTML panes of ``rotormodes.explore.app``, server side), for the
paper's Cases I-III and the bearingless example. Each change moves one
retention parameter (alternately up and down a slider step) or the rotor
speed; the median and the worst of ``REPEATS`` changes are printed. The
target is 100 ms for the paper's cases. Last, Case II on the example hub of
docs/ground-resonance.md (the ground-resonance margin recomputed on every
change of the retention).

Run: ``python benches/explore_bench.py``.
"""

from __future__ import annotations

import statistics
import time

from rotormodes.explore import Explorer, app
from rotormodes.io import load_example

CASES = {
    "I": "pitch_link.k_c",
    "II": "pitch_link.k_c",
    "III": "pitch_link.k_c",
    "bearingless": "snubber_damper.k",
}
REPEATS = 20


def changes(ex: Explorer, name: str):
    """Alternate slider steps of ``name``: up one option, back down."""
    p = ex.parameters[name]
    i = p.index()
    values = [p.options[i + 1], p.options[i]]
    for k in range(REPEATS):
        yield values[k % 2]


def bench(case: str, name: str, page: bool, hub=None) -> tuple[list[float], list[float]]:
    rotor = load_example(case)
    ex = Explorer(rotor, hub=hub, blades=4)
    widgets = {}
    if page:
        import panel as pn

        layout = app(ex)
        for w in layout.select(pn.widgets.Widget):
            widgets[w.name] = w
    rpm0 = ex.parameters["rpm"].value
    param, speed = [], []
    for v in changes(ex, name):
        t0 = time.perf_counter()
        if page:
            widgets[name].value = v
        else:
            ex.set(name, v)
            ex.compute()
        param.append(time.perf_counter() - t0)
    for k in range(REPEATS):
        v = rpm0 * (1.02 if k % 2 == 0 else 1.0)
        t0 = time.perf_counter()
        if page:
            widgets["rpm"].value = v
        else:
            ex.set("rpm", v)
            ex.compute()
        speed.append(time.perf_counter() - t0)
    return param, speed


def ms(ts: list[float]) -> str:
    return f"{1e3 * statistics.median(ts):6.1f} ms (worst {1e3 * max(ts):6.1f})"


def main() -> None:
    print(f"explorer response time, median of {REPEATS} changes (target 100 ms, paper cases)")
    for page in (False, True):
        print("compute only" if not page else "compute and page update (server side)")
        for case, name in CASES.items():
            param, speed = bench(case, name, page)
            print(f"  {case:12s} {name:18s} {ms(param)}   rpm {ms(speed)}")
    from rotormodes.ground_resonance import EXAMPLE_HUB

    print("compute only, with the example hub (ground resonance over the diagram's speeds)")
    param, speed = bench("II", "pitch_link.k_c", False, hub=EXAMPLE_HUB)
    print(f"  {'II':12s} {'pitch_link.k_c':18s} {ms(param)}   rpm {ms(speed)}")


if __name__ == "__main__":
    main()

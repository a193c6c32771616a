"""Prints the ratios of the criterion benchmarks (run
`cargo bench -p rotormodes-benches` first): each of our timings over the
faer baseline of the same group, and thread scaling. Reads
target/criterion/*/*/new/estimates.json (point estimates)."""

import json
import pathlib
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "target/criterion")


def est(group, name):
    f = root / group / name / "new" / "estimates.json"
    return json.loads(f.read_text())["mean"]["point_estimate"] if f.exists() else None


def show(group, ours, base):
    a, b = est(group, ours), est(group, base)
    if a is None or b is None:
        return
    print(
        f"{group:24} {ours:34} {a / 1e3:11.2f} us  / {base:34} {b / 1e3:11.2f} us  = {a / b:6.2f}x"
    )


for g in ("blade_matrices",):
    for n in ("N15", "N60"):
        v = est(g, n)
        if v:
            print(f"{g:24} {n:34} {v / 1e3:11.2f} us")
show("blade_build_stations", "n10000", "n1000")
show("retention_reassembly", "ours", "faer_bare_eigen")
show("complex_eigen_N15", "ours_quadratic", "faer_bare_eigen")
show("undamped_N15", "ours_symmetric", "faer_bare_eigen")
show("rotor_solve_N15", "ours_modes_with_shapes", "faer_bare_eigen")
show("rotor_solve_N15", "ours_eigenvalues_only", "faer_bare_eigenvalues")
for n in (20, 30, 60):
    show("eigenvalues_only_qr", f"hqr_n{n}", f"faer_evd_real_n{n}")
show("campbell_100_speeds", "ours_tracked", "faer_bare_eigen_x100_serial")
cant = "campbell_cantilever_enriched_100_speeds"
show(cant, "ours_tracked_1_thread", "faer_bare_eigen_x100_serial")
show(cant, "ours_tracked_1_thread", "faer_bare_self_adjoint_eigen_x100_serial")
show("sweep_10000_variants", "ours_eigenvalues_1_threads", "faer_bare_eigenvalues_x10000_serial")
show("sweep_10000_variants", "ours_eigenvalues_2_threads", "faer_bare_eigenvalues_x10000_serial")
show("sensitivities_N15", "ours_sensitivities_20_params", "ours_modes_with_shapes")
one = est("sweep_10000_variants", "ours_eigenvalues_1_threads")
two = est("sweep_10000_variants", "ours_eigenvalues_2_threads")
if one and two:
    print(f"thread scaling, 10,000-variant sweep: 1 thread / 2 threads = {one / two:.2f}x")

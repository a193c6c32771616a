"""The paper report's table of both bases (docs/theory.md §2): its numbers
are public API solves, and its reference is converged."""

import numpy as np
import pytest

import rotormodes as rm
from rotormodes.report import convergence


@pytest.fixture(scope="module")
def table():
    return convergence.basis_table()


def test_the_table_states_public_api_solves(table):
    for name in ("I", "II", "III"):
        rows = [r for r in table if r[0] == name]
        assert len(rows) == 6
        # The paper's basis is the default of rm.paper.case.
        paper = rm.paper.case(name).modes(rpm=286.0)
        case = rm.paper.case(name, modes=(5, 6, 2))
        enriched = rm.Rotor(case.blade.with_basis("enriched"), case.retention).modes(rpm=286.0)
        converged = rm.paper.case(name, modes=(30, 30, 20)).modes(rpm=286.0)
        for k, r in enumerate(rows):
            assert r[1] == converged.kind[k]
            assert r[2] == converged.frequency[k]
            assert r[3] == paper.frequency[k]
            assert r[5] == enriched.frequency[k]
            assert r[4] == pytest.approx(paper.frequency[k] / converged.frequency[k] - 1, abs=1e-15)
            assert r[6] == pytest.approx(
                enriched.frequency[k] / converged.frequency[k] - 1, abs=1e-15
            )


def test_the_reference_is_converged_and_the_bases_differ_as_stated(table):
    # Where both bases are converged they agree (theory §2: 3e-6): a richer
    # enriched basis against the (30, 30, 20) cantilever reference.
    for name in ("I", "III"):
        case = rm.paper.case(name, modes=(10, 10, 5))
        rich = rm.Rotor(case.blade.with_basis("enriched"), case.retention).modes(rpm=286.0)
        ref = [r[2] for r in table if r[0] == name]
        assert np.max(np.abs(rich.frequency[:6] / ref - 1)) < 1e-5
    # Theory §2's table at 286 rpm: the paper's basis within 5.4e-3, the
    # enriched (5, 6, 2) within 6.7e-6 on these cases.
    assert max(abs(r[4]) for r in table) < 6e-3
    assert max(abs(r[6]) for r in table) < 1e-5

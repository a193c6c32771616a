"""The accuracy tables of docs/theory.md ("Accuracy of the basis") are what
the code measures: worst relative error of the first six frequencies at 286
rpm against a (30, 30, 20) cantilever basis, within a factor 1.5 either way,
for the cantilever and the enriched basis."""

import numpy as np
import pytest

import rotormodes as rm

DOC = {  # docs/theory.md, Case I, II, III
    (4, 4, 2): (5.4e-3, 5.8e-4, 5.0e-3),
    (6, 6, 3): (8.8e-4, 1.2e-5, 8.1e-4),
    (8, 8, 4): (2.9e-4, 5.2e-6, 2.6e-4),
    (10, 10, 5): (1.2e-4, 2.6e-6, 1.1e-4),
    (14, 14, 7): (2.8e-5, 9.4e-7, 2.5e-5),
}
ENRICHED = {  # docs/theory.md, enriched basis at its default reference_rpm 350
    (4, 4, 2): (1.1e-3, 1.7e-3, 1.1e-3),
    (4, 5, 2): (5.2e-5, 4.5e-6, 4.0e-5),
    (5, 6, 2): (6.5e-6, 2.3e-6, 6.7e-6),
    (6, 7, 2): (1.7e-6, 1.6e-7, 1.5e-6),
}


@pytest.mark.parametrize("j, case", list(enumerate(["I", "II", "III"])))
def test_documented_basis_accuracy(j, case):
    ref = rm.paper.case(case, modes=(30, 30, 20)).modes(rpm=286).frequency[:6]
    for basis, table in (("cantilever", DOC), ("enriched", ENRICHED)):
        for modes, errs in table.items():
            rotor = rm.paper.case(case, modes=modes)
            blade = rotor.blade.with_basis(basis)
            assert blade.basis == basis
            f = rm.Rotor(blade, rotor.retention).modes(rpm=286).frequency[:6]
            err = np.max(np.abs(f / ref - 1))
            assert errs[j] / 1.5 < err < errs[j] * 1.5, (case, basis, modes, err)

"""The accuracy table of docs/theory.md ("Accuracy of the basis") is what the
code measures: worst relative error of the first six frequencies at 286 rpm
against a (30, 30, 20) basis, within a factor 1.5 either way."""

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


@pytest.mark.parametrize("j, case", list(enumerate(["I", "II", "III"])))
def test_documented_basis_accuracy(j, case):
    ref = rm.paper.case(case, modes=(30, 30, 20)).modes(rpm=286).frequency[:6]
    for modes, errs in DOC.items():
        f = rm.paper.case(case, modes=modes).modes(rpm=286).frequency[:6]
        err = np.max(np.abs(f / ref - 1))
        assert errs[j] / 1.5 < err < errs[j] * 1.5, (case, modes, err)

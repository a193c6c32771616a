"""Retention API contract and the paper's cases from Python."""

import math

import numpy as np
import pytest

import rotormodes as rm

INF = float("inf")


def case_ii_blade(**kw):
    return rm.Blade.from_frequencies(
        radius=6.096,
        attachment=0.3048,
        mass=11.36,
        i_yy=0.6671e-2,
        i_zz=0.1401,
        lag_rad_s=37.1,
        flap_rad_s=8.1,
        torsion_rad_s=180.2,
        **kw,
    )


def test_builder_chains_and_matches_paper_case_ii():
    # The README example's retention is paper Case II (Table 1) with δ3 = −30°.
    r = (
        rm.Retention()
        .root_springs(k_y=INF, k_z=INF, k_theta=0.3804e5)
        .pitch_link(k_c=0.1749e7, e_theta=0.1715)
        .lag_snubber(k_sxi=0.1751e6, lever=0.3048, h=0.0508)
        .flap_snubber(k_sbeta=0.0, lever=0.3048, h=0.0508)
        .lag_damper(c_xi=0.15e6, eps_xi=0.127)
    )
    assert isinstance(r, rm.Retention) and len(r) == 5
    ours = rm.Rotor(case_ii_blade(), r).modes(rpm=286)
    paper = rm.paper.case("II").modes(rpm=286)
    np.testing.assert_allclose(ours.frequency, paper.frequency, rtol=1e-12)
    # Eq. 13 with Table 1's Case II data: 9.640 rad/s for the rigid blade; the
    # flexible blade is within 0.1 %.
    assert ours.frequency[0] == pytest.approx(9.640, rel=1e-3)
    assert ours.kind[0] == "lag 1"


def test_every_element_builder():
    k5 = np.diag([1e6, 1e6, 1e6, 1e6, 1e5])
    r = (
        rm.Retention()
        .point(at=(0.0, 0.1, 0.0), direction=(0, 0, 1), k=1e6, c=10.0)
        .angular("xi", k=1e5, c=1.0)
        .root_stiffness(k5)
        .hinge(at=-0.2, kind="flap")
        .flexstrap(length=0.5, ei_lag=1e5, ei_flap=5e4, gj=5e4)
    )
    assert r.part_names == ["point", "angular", "root_stiffness", "hinge", "flexstrap"]
    m = rm.Rotor(case_ii_blade(), r).modes(rpm=200)
    assert len(m) > 0 and np.all(m.frequency > 0)
    assert "ei_lag_f" in r.params and r.params["point.k"] == 1e6


def test_with_params_and_unknown_name():
    r = rm.paper.case("I").retention
    r2 = r.with_params(delta3_deg=-30, h=0.2)
    assert r2.params["lag_snubber.h"] == 0.2 and r2.params["flap_snubber.h"] == 0.2
    assert r2.params["delta3_deg"] == -30
    assert r.params["h"] == 0.0508  # the original is unchanged
    with pytest.raises(rm.InputError, match="k_nope"):
        r.with_params(k_nope=1.0)


def test_rotor_shares_blade_across_retentions():
    rotor = rm.paper.case("I")
    rotor.modes(rpm=286)
    for kc in (1e4, 1e5, 1e6):
        rotor.with_params(k_c=kc).modes(rpm=286)
        rotor.with_retention(rm.Retention.clamped()).modes(rpm=300)
    assert rotor.matrix_builds == 1


def test_methods_agree_and_pseudo_refuses_rigid_elements():
    rotor = rm.paper.case("II")
    a = rotor.modes(rpm=286)
    b = rotor.modes(rpm=286, method="descriptor")
    np.testing.assert_allclose(a.frequency[:10], b.frequency[:10], rtol=1e-9)
    with pytest.raises(rm.InputError, match="lagrange"):
        rotor.modes(rpm=286, method="pseudo")
    soft = rotor.with_params(k_y=1e11, k_z=1e11).modes(rpm=286, method="pseudo")
    np.testing.assert_allclose(soft.frequency[:8], a.frequency[:8], rtol=1e-5)


def test_paper_cases_overrides_and_names():
    for name in rm.paper.CASES:
        m = rm.paper.case(name).modes(rpm=286)
        assert m.rpm == pytest.approx(286)
    with pytest.raises(rm.InputError, match="IV"):
        rm.paper.case("IV")
    r = rm.paper.case("II", modes=(6, 6, 3), k_c=1.7e4, delta3_deg=-35)
    assert r.blade.modes == (6, 6, 3)
    assert r.retention.params["k_c"] == 1.7e4


def test_redundant_constraint_warning_is_exposed():
    r = rm.Retention.clamped().hinge(at=-0.5)
    m = rm.Rotor(case_ii_blade(), r).modes(rpm=100)
    assert any("redundant" in w for w in m.warnings)


@pytest.mark.parametrize(
    "build, field",
    [
        (lambda r: r.point(at=(math.nan, 0, 0), direction=(0, 1, 0), k=1.0), "point.x"),
        (lambda r: r.point(at=(0, 0, 0), direction=(0, 0, 0), k=1.0), "direction"),
        (lambda r: r.point(at=(0, 0, 0), direction=(0, 1, 0), k=-1.0), "point.k"),
        (lambda r: r.angular("xi", c=INF), "angular.c"),
        (lambda r: r.angular("zeta", k=1.0), "zeta"),
        (lambda r: r.hinge(at=0.5), "hinge.at"),
        (lambda r: r.hinge(at=-0.5, kind="twist"), "twist"),
        (lambda r: r.lag_damper(c_xi=INF, eps_xi=0.1), "c_xi"),
        (lambda r: r.root_stiffness(np.ones((4, 4))), "5x5"),
        (lambda r: r.point(at=(0, 0), direction=(0, 1, 0)), "3 components"),
    ],
)
def test_bad_elements(build, field):
    with pytest.raises(rm.InputError, match=field):
        build(rm.Retention())


def test_bad_types():
    with pytest.raises(rm.InputTypeError, match="k_c"):
        rm.Retention().pitch_link(k_c="stiff", e_theta=0.1)
    with pytest.raises(rm.InputTypeError, match="retention"):
        rm.Rotor(case_ii_blade(), retention=42)


def test_generic_builder_makes_what_each_named_builder_makes():
    # `Retention.add(type, **params)` reads the parameters as an input
    # file's `[[retention]]` table does: the same part as the element's own
    # method, for every element type that has one.
    pairs = [
        (
            rm.Retention().point(at=(0.1, 0.0, 0.0), direction=(0, 0, 1), k=1e6),
            rm.Retention().add("point", at=np.array([0.1, 0.0, 0.0]), direction=(0, 0, 1), k=1e6),
        ),
        (
            rm.Retention().angular("phi", k=1e4, loss_factor=0.1),
            rm.Retention().add("angular", dof="phi", k=1e4, loss_factor=0.1),
        ),
        (
            rm.Retention().hinge(at=-0.2, kind="flap"),
            rm.Retention().add("hinge", at=-0.2, kind="flap"),
        ),
        (
            rm.Retention().flexstrap(length=0.5, ei_lag=1e5, ei_flap=5e4, gj=5e4),
            rm.Retention().add("flexstrap", length=0.5, ei_lag=1e5, ei_flap=5e4, gj=5e4),
        ),
        (
            rm.Retention().flexbeam(
                span=[0.0, 0.2, 0.4], ei_lag=[2e5, 1e5, 1e5], ei_flap=3e4, gj=2e3
            ),
            rm.Retention().add(
                "flexbeam", span=[0.0, 0.2, 0.4], ei_lag=[2e5, 1e5, 1e5], ei_flap=3e4, gj=2e3
            ),
        ),
    ]
    for named, generic in pairs:
        assert generic.to_toml() == named.to_toml()
    r = rm.Retention().add("angular", dof="xi", k=5e4, name="lag_spring")
    assert r.part_names == ["lag_spring"] and r.params["lag_spring.k"] == 5e4


def test_elastomeric_bearing_is_its_point_and_angular_springs():
    # An elastomeric bearing's rates act on the rows of point springs at its
    # position (radial, in-plane and out-of-plane) and of angular springs
    # (cocking on lag and flap, torsion on pitch), each with the elastomer's
    # loss factor (docs/theory.md §3): at the attachment, built from those
    # independent elements, the rotor has the same eigenvalues, damped, at
    # speed.
    kr, kc, kt, eta = 4e6, 3e4, 2e3, 0.15
    bearing = rm.Retention().add(
        "elastomeric_bearing", k_radial=kr, k_cocking=kc, k_torsion=kt, loss_factor=eta
    )
    springs = (
        rm.Retention()
        .point(at=(0, 0, 0), direction=(0, 1, 0), k=kr, loss_factor=eta)
        .point(at=(0, 0, 0), direction=(0, 0, 1), k=kr, loss_factor=eta)
        .angular("xi", k=kc, loss_factor=eta)
        .angular("beta", k=kc, loss_factor=eta)
        .angular("phi", k=kt, loss_factor=eta)
    )
    blade = case_ii_blade()
    a = rm.Rotor(blade, bearing).modes(rpm=250.0)
    b = rm.Rotor(blade, springs).modes(rpm=250.0)
    np.testing.assert_allclose(a.eigenvalues[:8], b.eigenvalues[:8], rtol=1e-10)
    assert np.all(a.damping_ratio[:8] > 0)  # the loss factor dissipates
    # Its design parameters, with their declared units, in sensitivities.
    assert bearing.param_units["elastomeric_bearing.k_radial"] == "N/m"
    s = rm.Rotor(blade, bearing).sensitivities(250.0, ["elastomeric_bearing.k_torsion"])
    assert np.all(np.isfinite(s.d_frequency)) and np.any(s.d_frequency != 0)


def test_rigid_elastomeric_bearing_is_the_hinge_at_its_point():
    # With an infinite radial rate the bearing pins its point, and the
    # tension it carries from the attachment gives the cuff terms T0*l: the
    # hinge there, whose offset frequencies tests/test_hinges.py checks
    # against the closed form; at speed, with a pitch spring on both.
    at = -0.12
    pinned = rm.Retention().add("elastomeric_bearing", at=at, k_radial=math.inf, k_torsion=1e4)
    hinge = rm.Retention().hinge(at=at, kind="both").angular("phi", k=1e4)
    blade = case_ii_blade()
    for rpm in (0.0, 150.0, 300.0):
        np.testing.assert_allclose(
            rm.Rotor(blade, pinned).modes(rpm=rpm).frequency[:6],
            rm.Rotor(blade, hinge).modes(rpm=rpm).frequency[:6],
            rtol=1e-9,
        )
    # A nearly rigid uniform blade (mass from the attachment a to R) pinned
    # at e = a + at: nu_flap^2 = 1 + e S/I and nu_lag^2 = e S/I, with
    # S = int_a^R (r - e) m dr and I = int_a^R (r - e)^2 m dr (Coleman &
    # Feingold, NACA Report 1351); the elastic blade's error is about 1/EI.
    a, radius = 0.5, 5.0
    e = a + at
    stiff = rm.Blade.uniform(
        radius=radius,
        attachment=a,
        mass=10.0,
        i_yy=1e-3,
        i_zz=1e-3,
        ei_flap=1e11,
        ei_lag=1e12,
        gj=1e13,
    )
    s_b = ((radius - e) ** 2 - (a - e) ** 2) / 2
    i_b = ((radius - e) ** 3 - (a - e) ** 3) / 3
    rpm = 300.0
    om = rpm * math.pi / 30
    m = rm.Rotor(stiff, pinned.with_params(**{"elastomeric_bearing.k_torsion": 1e9})).modes(rpm=rpm)
    flap = m.frequency[list(m.kind).index("flap 1")]
    lag = m.frequency[list(m.kind).index("lag 1")]
    assert flap / om == pytest.approx(math.sqrt(1 + e * s_b / i_b), rel=1e-4)
    assert lag / om == pytest.approx(math.sqrt(e * s_b / i_b), rel=1e-4)


@pytest.mark.parametrize(
    "params, field, error",
    [
        (dict(k_radal=1.0), "k_radal", rm.InputError),
        (dict(k_radial=-1.0), "elastomeric_bearing.k_radial", rm.InputError),
        (dict(k_radial=[1.0, 2.0]), "k_radial", rm.InputError),
        (dict(k_radial=object()), "k_radial", rm.InputTypeError),
        (
            dict(k_torsion=math.inf, loss_factor=0.1),
            "elastomeric_bearing.loss_factor",
            rm.InputError,
        ),
    ],
)
def test_generic_builder_errors_name_the_field(params, field, error):
    with pytest.raises(error) as e:
        rm.Retention().add("elastomeric_bearing", **params)
    assert e.value.field == field
    with pytest.raises(rm.InputError, match="did you mean `elastomeric_bearing`"):
        rm.Retention().add("elastomeric_bearng")

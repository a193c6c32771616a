"""The native classes carry their own methods (none is attached from Python
at import), and the tracked results (``Campbell``, ``Sweep``) are typed
results of the Rust core with numpy arrays."""

import inspect
import math
import pickle
import types
import warnings

import numpy as np
import pytest

import rotormodes as rm
from rotormodes import _core

NATIVE = (
    rm.Blade,
    rm.Retention,
    rm.Rotor,
    rm.Modes,
    rm.Aerodynamics,
    rm.Hover,
    rm.HoverSweep,
    rm.Campbell,
    rm.Sweep,
    rm.ground_resonance.GroundResonanceModes,
    rm.ground_resonance.Coleman,
    rm.Solved,
    rm.EnergyByPart,
    rm.Sensitivities,
    rm.ground_resonance.LagDamping,
)
NATIVE_KINDS = (
    types.BuiltinFunctionType,
    types.MethodDescriptorType,
    types.GetSetDescriptorType,
    types.WrapperDescriptorType,
    types.ClassMethodDescriptorType,
)


def native(attr) -> bool:
    """Whether a class attribute is the extension module's own (through
    the keyword check's wrapper, which keeps the wrapped callable)."""
    if isinstance(attr, staticmethod):
        attr = attr.__func__
    while getattr(attr, "_keywords_checked", False):
        attr = attr.__wrapped__
    return isinstance(attr, NATIVE_KINDS)


@pytest.mark.parametrize("cls", NATIVE, ids=lambda c: c.__name__)
def test_every_method_of_a_native_class_is_native(cls):
    assert cls.__module__ == "rotormodes._core"
    foreign = [
        name
        for name, attr in vars(cls).items()
        if (not name.startswith("__") or name == "__init__") and not native(attr)
    ]
    assert not foreign, f"{cls.__name__}: attached from Python: {foreign}"


def test_the_methods_once_attached_are_there_with_their_signatures():
    expected = {
        rm.Rotor: [
            *("campbell", "sweep", "sensitivities", "solve_for", "explore", "from_bmodes"),
            *("hover", "hover_stability", "hover_campbell", "hover_sensitivities"),
        ],
        rm.Blade: ["from_bmodes", "from_elastodyn", "to_bmodes"],
        rm.Modes: ["plot_shapes", "_repr_html_", "energy_by_part"],
        rm.HoverSweep: ["plot"],
    }
    for cls, names in expected.items():
        for name in names:
            assert native(vars(cls)[name]), f"{cls.__name__}.{name}"
    sig = inspect.signature(rm.Rotor.campbell)
    assert sig.parameters["n_modes"].default == 8
    sig = inspect.signature(rm.Rotor.solve_for)
    assert sig.parameters["mode"].default == "lag 1"
    assert sig.parameters["rpm"].kind is inspect.Parameter.KEYWORD_ONLY
    sig = inspect.signature(rm.Blade.to_bmodes)
    assert [sig.parameters[p].default for p in ("rpm", "hub_conn", "n_el")] == [0.0, 1, 40]
    sig = inspect.signature(rm.Modes.plot_shapes)
    assert sig.parameters["stations"].default == 60


def test_a_misspelt_keyword_of_a_new_native_method_answers_did_you_mean(bir):
    rotor = rm.Rotor(rm.Blade.uniform(**bir, modes=(2, 4, 1)))
    with pytest.raises(TypeError, match="did you mean `n_modes`"):
        rotor.campbell([0.0, 30.0], n_mode=3)
    with pytest.raises(TypeError, match="did you mean `stations`"):
        rotor.modes(rpm=10.0).plot_shapes(station=10)


def test_campbell_units_against_the_wright_et_al_frequency(bir):
    # Bir's blade at Ω = 6 rad/s: first flap 7.3604 rad/s (Wright et al.
    # 1982, as test_api.py), i.e. 7.3604/6 per rev and 7.3604/2π Hz.
    rotor = rm.Rotor(rm.Blade.uniform(**bir, modes=(8, 8, 2)))
    rpm = np.array([0.0, 3.0 * 30.0 / math.pi, 6.0 * 30.0 / math.pi])
    c = rotor.campbell(rpm, n_modes=3)
    assert isinstance(c, _core.Campbell) and rm.Campbell is _core.Campbell
    j = c.kind.index("flap 1")
    assert c.frequency[2, j] == pytest.approx(7.3604, rel=1e-4)
    assert c.per_rev[2, j] == pytest.approx(7.3604 / 6.0, rel=1e-4)
    assert c.frequency_hz[2, j] == pytest.approx(7.3604 / (2 * math.pi), rel=1e-4)
    np.testing.assert_allclose(c.omega, rpm * math.pi / 30.0, rtol=1e-15)
    np.testing.assert_allclose(c.frequency_hz, c.frequency / (2 * math.pi), rtol=1e-15)
    assert np.isnan(c.per_rev[0]).all()  # undefined at rest
    np.testing.assert_allclose(c.per_rev[1:], c.frequency[1:] / c.omega[1:, None], rtol=1e-15)
    assert c.reference_rpm == rpm[c.reference]
    assert c.frequency.shape == c.damping_ratio.shape == c.real_part.shape == (3, 3)
    assert c.energy_fractions.shape == (3, 3, 3) and len(c.kind_at) == 3
    df = c.to_pandas()
    assert len(df) == 9 and df["frequency_rad_s"].iloc[3 * 2 + j] == c.frequency[2, j]
    header, body = c.rows()
    assert header[0] == "rpm" and body[2][1 + j] == c.frequency[2, j]
    with pytest.raises(AttributeError):
        c.frequency = None  # frozen, as the dataclass was
    assert "Campbell(rpm=array(" in repr(c) and "<table>" in c._repr_html_()


def test_sweep_grid_shapes_and_long_table(bir):
    rotor = rm.Rotor(rm.Blade.uniform(**bir, modes=(2, 4, 1)))
    s = rotor.sweep("rpm", [10.0, 20.0, 30.0], n_modes=2)
    assert isinstance(s, _core.Sweep) and s.values2 is None and s.parameter2 is None
    assert s.frequency.shape == (3, 2)
    g = rotor.sweep(
        "rpm", [10.0, 20.0, 30.0], n_modes=2, parameter2="coning_deg", values2=[0.0, 2.0]
    )
    assert g.frequency.shape == g.damping_ratio.shape == g.real_part.shape == (2, 3, 2)
    # the first parameter fastest: the point (coning 2°, 30 rpm) is the last
    np.testing.assert_array_equal(g.frequency[0], s.frequency)
    df = g.to_pandas()
    assert list(df.columns[:2]) == ["rpm", "coning_deg"] and len(df) == 12
    last = df.iloc[-1]
    assert (last["rpm"], last["coning_deg"]) == (30.0, 2.0)
    assert last["frequency_rad_s"] == g.frequency[1, 2, 1]
    assert g.rows()[1][0][1:3] == list(s.frequency[0])


def test_the_name_change_warning_is_attributed_to_the_callers_line():
    rotor = rm.paper.case("II")
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        c = rotor.campbell(np.linspace(0, 400, 11), n_modes=6)
    notes = [x for x in w if "change name along the diagram" in str(x.message)]
    assert c.warnings and len(notes) == 1 and notes[0].filename == __file__


def test_coleman_images_are_the_cyclic_modes_on_a_rigid_hub():
    # On a hub that cannot move, the cyclic lag modes are the isolated
    # blade's rotating-frame root seen in the fixed frame: exactly at
    # |ω − Ω| (regressing) and ω + Ω (progressing), the multiblade
    # transformation's images (Coleman & Feingold, NACA Report 1351, 1958; docs/theory.md §7).
    hub = dict(m_x=2000.0, m_y=2000.0, k_x=1e14, k_y=1e14)
    gr = rm.GroundResonance(rm.paper.case("II"), 4, hub)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        c = gr.coleman(np.linspace(50.0, 400.0, 8))
    assert isinstance(c, _core.Coleman)
    reg, prog = c.images()
    om = c.rpm * math.pi / 30.0
    np.testing.assert_allclose(c.omega, om, rtol=1e-15)
    np.testing.assert_allclose(reg, np.abs(c.rotating - om[:, None]), rtol=1e-15)
    np.testing.assert_allclose(prog, c.rotating + om[:, None], rtol=1e-15)
    k, kp = c.labels.index("regressing lag"), c.labels.index("progressing lag")
    np.testing.assert_allclose(c.frequency[:, k], reg[:, 0], rtol=1e-9)
    np.testing.assert_allclose(c.frequency[:, kp], prog[:, 0], rtol=1e-9)
    assert c.stable and c.unstable_bands == [] and "Coleman(rpm=array(" in repr(c)
    m = gr.modes(286.0)
    assert isinstance(m, _core.GroundResonanceModes) and len(m) == len(m.kind)
    label, zeta = m.least_damped()
    assert zeta == m.damping_ratio.min() and label == m.labels[int(np.argmin(m.damping_ratio))]
    assert m.is_stable == bool(np.all(m.stable)) and "regressing lag" in m.table()


def test_campbell_and_sweep_pickle_round_trip(bir):
    # Dask workers send results back pickled: everything comes back exact.
    rotor = rm.Rotor(rm.Blade.uniform(**bir, modes=(2, 4, 1))).with_operating(rpm=25.0)
    c = rotor.campbell([0.0, 10.0, 20.0, 30.0], n_modes=3)
    back = pickle.loads(pickle.dumps(c))
    assert isinstance(back, rm.Campbell)
    for name in ("rpm", "frequency", "damping_ratio", "real_part", "energy_fractions", "per_rev"):
        np.testing.assert_array_equal(getattr(back, name), getattr(c, name))
    for name in ("kind", "kind_at", "labels", "reference", "warnings", "refinements"):
        assert getattr(back, name) == getattr(c, name)
    assert back.operating_rpm == c.operating_rpm == 25.0
    assert back._source[1:] == c._source[1:] and back._source[0].to_toml() == rotor.to_toml()
    g = rotor.sweep("rpm", [10.0, 20.0], n_modes=2, parameter2="coning_deg", values2=[0.0, 1.0])
    back = pickle.loads(pickle.dumps(g))
    assert back.frequency.shape == (2, 2, 2) and back.parameter2 == "coning_deg"
    np.testing.assert_array_equal(back.frequency, g.frequency)
    np.testing.assert_array_equal(back.values2, g.values2)
    assert (back.parameter, back.rpm_base, back.kind_at) == (g.parameter, g.rpm_base, g.kind_at)


def test_ground_resonance_results_pickle_round_trip():
    gr = rm.GroundResonance(rm.paper.case("II", c_xi=0.0), 4, rm.ground_resonance.EXAMPLE_HUB)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        c = gr.coleman(np.linspace(0.0, 400.0, 9))
    back = pickle.loads(pickle.dumps(c))
    assert isinstance(back, rm.ground_resonance.Coleman) and back.bands == c.bands
    for name in ("rpm", "frequency", "damping_ratio", "real_part", "rotating", "left_out"):
        np.testing.assert_array_equal(getattr(back, name), getattr(c, name))
    for name in ("kind", "labels", "labels_at", "blade_kind", "hub_frequencies", "warnings"):
        assert getattr(back, name) == getattr(c, name)
    np.testing.assert_array_equal(back.images()[0], c.images()[0])
    m = gr.modes(286.0)
    back = pickle.loads(pickle.dumps(m))
    np.testing.assert_array_equal(back.eigenvalues, m.eigenvalues)
    assert back.table() == m.table() and back.least_damped() == m.least_damped()
    np.testing.assert_array_equal(back.blade["mass"], m.blade["mass"])


def test_solved_is_typed_compares_and_pickles():
    rotor = rm.paper.case("II")
    w = rotor.solve_for("k_sxi", "lag 1", frequency=10.0, rpm=286.0, bounds=(0.0, 1e6))
    assert isinstance(w, _core.Solved) and w.quantity == "frequency" and w.target == 10.0
    assert abs(w.achieved / 10.0 - 1) < 1e-9 and w.iterations >= w.bisections
    assert pickle.loads(pickle.dumps(w)) == w
    assert repr(w).startswith("Solved(parameter='k_sxi', value=") and "mode='lag 1'" in repr(w)
    with pytest.raises(AttributeError):
        w.value = 0.0


def test_energy_by_part_is_typed_and_pickles():
    m = rm.paper.case("II").modes(rpm=286.0)
    e = m.energy_by_part()
    assert isinstance(e, _core.EnergyByPart) and e.kind == m.kind
    np.testing.assert_array_equal(e.frequency, m.frequency)
    np.testing.assert_allclose(e.strain.sum(axis=1), 1.0, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(e.dissipation, e.viscous + e.structural)
    assert e.share("lag 1", e.parts[0]) == e.strain[m.kind.index("lag 1"), 0]
    assert e.table(None).count("\n") >= e.table().count("\n") and "<table>" in e._repr_html_()
    back = pickle.loads(pickle.dumps(e))
    np.testing.assert_array_equal(back.strain, e.strain)
    assert back.parts == e.parts and back.table() == e.table()


def test_sensitivities_are_typed_and_pickle():
    rotor = rm.paper.case("II")
    s = rotor.sensitivities(286.0, ["c_xi", "k_xi"])
    assert isinstance(s, _core.Sensitivities) and s.parameters == ["c_xi", "k_xi"]
    assert s.d_frequency.shape == (len(s.kind), 2) and s.rpm == 286.0
    nf, nz = s.normalized()
    np.testing.assert_array_equal(nf, s.normalized_frequency)
    back = pickle.loads(pickle.dumps(s))
    np.testing.assert_array_equal(back.d_eigenvalue, s.d_eigenvalue)
    assert back.table() == s.table() and back.reasons == s.reasons
    assert "<table>" in s._repr_html_() and len(s.to_pandas()) == 2 * len(s.kind)


def test_lag_damping_is_typed_and_pickles():
    gr = rm.GroundResonance(rm.paper.case("II"), 4, rm.ground_resonance.EXAMPLE_HUB)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d = gr.required_lag_damping(rpm=(0.0, 400.0), n_rpm=21)
    assert isinstance(d, _core.LagDamping) and float(d) == d.value > 0.0
    assert d.parameter == "c_xi" and d.unit == "N·s/m" and "lag damper" in d.element
    assert d.worst_damping_ratio >= d.margin - 1e-9 and d.undamped_worst < d.worst_damping_ratio
    assert pickle.loads(pickle.dumps(d)) == d and repr(d).startswith("LagDamping(parameter='c_xi'")

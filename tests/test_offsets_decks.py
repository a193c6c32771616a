"""Section offsets and tip-mass geometry read from real blade decks, side by
side with pybmodes (PyPI 1.19.1, a port of NREL's BModes), and the offsets'
effect on the modes against Dokumaci's exact coupled bending-torsion
solution (docs/theory.md §2, "Section offsets and point masses").

The certification decks are BModes' own (NREL BModes 3.00, CertTest
``Test01_nonunif_blade`` and ``Test02_blade_with_tip_mass``, public at
github.com/old-NWTC/BModes, with the section file ``blade_sec_props.dat``
and the frequencies BModes computed, ``TestFiles/*.out``), transcribed
below and written out by the test. How BModes uses the offsets (G. Bir,
User's Guide to BModes, NREL/TP-500-39133, 2007, and its source, which
pybmodes follows): the c.g. offset couples torsion to flap and lag through
the mass and the centrifugal terms, as ours; the shear-centre offset enters
only through ``tc_offst - sc_offst`` times the axial stiffness (a bending-
stretching coupling), whereas ours twists the section about its shear
centre; the tip mass is left out of the centrifugal force; and the
``cm_axial`` line is read as the tip mass's chordwise offset. Each
comparison below accounts for these.
"""

import io
import pathlib

import numpy as np
import pytest
from scipy.linalg import expm
from scipy.optimize import brentq

import rotormodes as rm

# BModes CertTest/blade_sec_props.dat: sec_loc, str_tw (= tw_iner), mass_den,
# flp_iner, edge_iner, flp_stff, edge_stff, tor_stff, axial_stff, cg_offst,
# sc_offst (tc_offst is 0 throughout).
CERT_SECTIONS = np.loadtxt(
    io.StringIO(
        """
0.00000 11.100 1447.607 646.044 646.044 7681.46E+06 7681.46E+06 2655.23E+06 17152.7E+06 0.000 0.000
0.02105 11.100 180.333 80.480 80.480 1169.87E+06 1169.87E+06 408.80E+06 2640.8E+06 0.000 0.000
0.05263 11.100 181.672 68.241 80.113 1020.62E+06 1092.28E+06 343.81E+06 2611.3E+06 0.032 -0.005
0.10526 11.100 183.905 47.842 79.502 771.88E+06 962.97E+06 235.50E+06 2562.1E+06 0.086 -0.014
0.15789 11.100 186.138 27.444 78.892 523.14E+06 833.66E+06 127.19E+06 2512.9E+06 0.140 -0.023
0.21053 11.100 188.370 7.045 78.281 274.40E+06 704.35E+06 18.87E+06 2463.6E+06 0.194 -0.032
0.26316 9.500 178.321 5.963 68.302 234.57E+06 614.65E+06 16.80E+06 2332.8E+06 0.188 -0.020
0.31579 7.900 168.271 4.881 58.323 194.74E+06 524.96E+06 14.72E+06 2202.0E+06 0.182 -0.007
0.36842 6.300 158.222 3.799 48.344 154.90E+06 435.26E+06 12.64E+06 2071.2E+06 0.176 0.005
0.42105 4.700 148.172 2.717 38.366 115.07E+06 345.57E+06 10.56E+06 1940.4E+06 0.170 0.018
0.47368 3.100 138.123 1.635 28.387 75.23E+06 255.87E+06 8.48E+06 1809.6E+06 0.164 0.030
0.52632 2.600 122.896 1.367 24.050 62.49E+06 217.87E+06 7.12E+06 1605.3E+06 0.168 0.038
0.57895 2.100 107.669 1.099 19.714 49.75E+06 179.86E+06 5.76E+06 1401.1E+06 0.172 0.047
0.63158 1.600 92.442 0.831 15.377 37.01E+06 141.86E+06 4.40E+06 1196.8E+06 0.176 0.055
0.68421 1.100 77.215 0.564 11.041 24.27E+06 103.85E+06 3.04E+06 992.6E+06 0.179 0.063
0.73684 0.600 61.988 0.296 6.704 11.53E+06 65.85E+06 1.68E+06 788.3E+06 0.183 0.071
0.78947 0.480 51.861 0.240 5.513 9.27E+06 54.25E+06 1.38E+06 654.3E+06 0.190 0.077
0.84211 0.360 41.734 0.185 4.322 7.01E+06 42.66E+06 1.08E+06 520.4E+06 0.198 0.082
0.89474 0.240 31.607 0.130 3.130 4.75E+06 31.06E+06 0.78E+06 386.4E+06 0.205 0.087
0.94737 0.120 21.480 0.074 1.939 2.49E+06 19.47E+06 0.48E+06 252.4E+06 0.212 0.092
1.00000 0.000 11.353 0.019 0.747 0.23E+06 7.87E+06 0.18E+06 118.5E+06 0.220 0.098
"""
    )
)
CERT_MESH = (0.0, 0.08, 0.16, 0.24, 0.32, 0.40, 0.48, 0.56, 0.64, 0.72, 0.80, 0.90, 1.0)
# Both decks: radius 35 m, hub_rad 1.75 m, 60 rpm (Test02 also has a
# speed multiplier of 2, which its .out does not apply); Test02's tip mass
# 40 kg, cm_loc 0.05 m, cm_axial 0, ixx_tip 10, iyy_tip 1.75, izz_tip
# 2.5 kg·m², no products of inertia.
TIP02 = dict(tip_mass=40.0, cm_loc=0.05, cm_axial=0.0, ixx_tip=10.0, iyy_tip=1.75, izz_tip=2.5)
# BModes' frequencies on the decks' 12-element meshes (Hz, TestFiles/*.out).
BMODES_OUT = {
    "Test01": (1.7517, 1.9444, 4.1912, 6.3492, 8.2913, 10.250, 14.021, 14.536),
    "Test02": (1.6266, 1.8294, 3.6155, 5.6497, 7.3368, 9.9827, 12.582, 13.006),
}


def write_cert_deck(
    d, name, *, rpm=60.0, rpm_mult=1.0, tip=None, sc=True, mesh=CERT_MESH, products=(0, 0, 0)
):
    """A certification deck: BModes' main file fields and its section table."""
    d = pathlib.Path(d)
    t = CERT_SECTIONS
    rows = "\n".join(
        " ".join(f"{x:.6g}" for x in (r[0], r[1], r[1], *r[2:10], r[10] if sc else 0.0, 0.0))
        for r in t
    )
    sec = d / f"{name}_sec.dat"
    sec.write_text(
        "Blade section properties\n"
        f"{len(t)}        n_secs:     number of blade sections (-)\n\n"
        "sec_loc str_tw tw_iner mass_den flp_iner edge_iner flp_stff edge_stff tor_stff "
        "axial_stff cg_offst sc_offst tc_offst\n"
        "(-) (deg) (deg) (kg/m) (kg-m) (kg-m) (Nm^2) (Nm^2) (Nm^2) (N) (m) (m) (m)\n"
        f"{rows}\n"
    )
    tip = {**dict.fromkeys(TIP02, 0.0), **(tip or {})}
    ixy, izx, iyz = products
    el = " ".join(f"{x:.8f}" for x in mesh)
    bmi = d / f"{name}.bmi"
    bmi.write_text(f"""======================   BModes v3.00 Main Input File  ==================
{name}

--------- General parameters ----------------------------------------------
false     Echo        Echo input file contents to *.echo file if true.
1         beam_type   1: blade, 2: tower (-)
{rpm!r}      rot_rpm:    rotor speed (rpm)
{rpm_mult!r}       rpm_mult:   rotor speed multiplicative factor (-)
35.0      radius:     rotor tip radius (m)
1.75      hub_rad:    hub radius (m)
0.        precone:    built-in precone angle (deg)
0.        bl_thp:     blade pitch setting (deg)
1         hub_conn:   1: cantilevered
20        modepr:     number of modes to be printed (-)
t         TabDelim    (true: tab-delimited output tables)
f         mid_node_tw  (false: no mid-node outputs)

--------- Blade-tip or tower-top mass properties ----------------------------
{tip["tip_mass"]!r}       tip_mass    blade-tip mass (kg)
{tip["cm_loc"]!r}      cm_loc      tip-mass c.m. offset along the tip section y axis (m)
{tip["cm_axial"]!r}        cm_axial    tip-mass c.m. axial offset (m)
{tip["ixx_tip"]!r}      ixx_tip     lag mass moment of inertia (kg-m^2)
{tip["iyy_tip"]!r}      iyy_tip     flap mass moment of inertia (kg-m^2)
{tip["izz_tip"]!r}       izz_tip     torsion mass moment of inertia (kg-m^2)
{float(ixy)!r}        ixy_tip     cross product of inertia (kg-m^2)
{float(izx)!r}        izx_tip     cross product of inertia (kg-m^2)
{float(iyz)!r}        iyz_tip     cross product of inertia (kg-m^2)

--------- Distributed-property identifiers ----------------------------------
1         id_mat:     material_type [1: isotropic]
'{sec.name}' sec_props_file   name of beam section properties file (-)

Property scaling factors..............................
1.0       sec_mass_mult:   mass density multiplier (-)
1.0       flp_iner_mult:   flap inertia multiplier (-)
1.0       lag_iner_mult:   lag inertia multiplier (-)
1.0       flp_stff_mult:   flap bending stiffness multiplier (-)
1.0       edge_stff_mult:  lag bending stiffness multiplier (-)
1.0       tor_stff_mult:   torsion stiffness multiplier (-)
1.0       axial_stff_mult: axial stiffness multiplier (-)
1.0       cg_offst_mult:   cg offset multiplier (-)
1.0       sc_offst_mult:   shear center multiplier (-)
1.0       tc_offst_mult:   tension center multiplier (-)

--------- Finite element discretization ------------------------------------
{len(mesh) - 1}        nselt:     no of blade elements (-)
Distance of element boundary nodes from blade root (normalized), el_loc()
{el}

END of Main Input File Data ***********************************************
""")
    return bmi


def test_certification_decks_import_whole(tmp_path):
    """Both certification decks read with no ``ignore=``: every offset, the
    axial stiffness, the inertia twist and the tip mass's geometry."""
    t = CERT_SECTIONS
    for name, tip, mult in (("t01", None, 1.0), ("t02", TIP02, 2.0)):
        rotor = rm.Rotor.from_bmodes(write_cert_deck(tmp_path, name, tip=tip, rpm_mult=mult))
        s = rotor.blade.sections
        assert rotor.blade.radius == 35.0 and rotor.blade.attachment == 1.75
        np.testing.assert_allclose(s["span"], t[:, 0] * 33.25, rtol=1e-12)
        np.testing.assert_allclose(s["cg_offset"], t[:, 9], rtol=1e-12)
        np.testing.assert_allclose(s["shear_offset"], t[:, 10], rtol=1e-12)
        np.testing.assert_array_equal(s["tension_offset"], 0.0)
        np.testing.assert_allclose(s["ea"], t[:, 8], rtol=1e-12)
        np.testing.assert_allclose(s["inertia_twist_deg"], t[:, 1], rtol=1e-12)
        masses = rotor.blade.point_masses
        if tip is None:
            assert masses == []
        else:
            (p,) = masses
            assert p["s"] == pytest.approx(33.25) and p["mass"] == 40.0
            assert (p["chordwise"], p["normal"], p["axial"]) == (0.05, 0.0, 0.0)
            # About the blade axis (izz_tip), the chord (iyy_tip), its normal (ixx_tip).
            assert p["inertia"] == (2.5, 1.75, 10.0)


def test_nrel5mw_deck_imports_whole():
    pybmodes = pytest.importorskip("pybmodes")
    deck = (
        pathlib.Path(pybmodes.__file__).parent
        / "_examples/sample_inputs/reference_turbines/01_nrel5mw_land/01_nrel5mw_land_blade.bmi"
    )
    rotor = rm.Rotor.from_bmodes(deck)
    s = rotor.blade.sections
    assert np.all(np.isfinite(s["ea"])) and np.all(s["ea"] > 0)
    f = rotor.modes(rpm=12.1).frequency
    assert np.all(np.isfinite(f))


def test_what_is_refused_is_listed_at_once(tmp_path):
    bmi = write_cert_deck(tmp_path, "p", tip=TIP02, products=(0.1, 0.2, 0.0))
    with pytest.raises(rm.InputError) as e:
        rm.Blade.from_bmodes(bmi)
    err = e.value
    assert [r["field"] for r in err.refused] == ["ixy_tip", "izx_tip"]
    assert [r["line"] for r in err.refused] == [25, 26]
    assert (err.field, err.line, err.file) == ("ixy_tip", 25, str(bmi))
    assert "ixy_tip" in str(err) and "izx_tip" in str(err)
    # Dropped knowingly, the rest of the deck is read.
    rm.Blade.from_bmodes(bmi, ignore=("ixy_tip", "izx_tip"))


# --- side by side with pybmodes ---------------------------------------------


def peer(bmi, n=8):
    from pybmodes_deck import pybmodes_frequencies

    return pybmodes_frequencies(bmi, n)[0][:n]


def even(n):
    return tuple(np.linspace(0.0, 1.0, n + 1))


def ours(bmi, rpm, modes):
    return np.asarray(rm.Rotor.from_bmodes(bmi, modes=modes).modes(rpm=rpm).frequency[:8])


@pytest.mark.peer
def test_certification_meshes_reproduce_bmodes_and_their_error(tmp_path):
    """pybmodes on the decks' own 12-element meshes gives BModes' published
    frequencies; those meshes are 1-5 % from pybmodes' converged values."""
    pytest.importorskip("pybmodes")
    hz = 2 * np.pi
    # Test02's .out is at 60 rpm: its deck's `romg_mult` = 2 line is not
    # applied by BModes 3.00 (nor by pybmodes, which reads it by label).
    cases = {"Test01": dict(), "Test02": dict(tip=TIP02)}
    for name, kw in cases.items():
        f12 = peer(write_cert_deck(tmp_path, name + "_12", **kw)) / hz
        np.testing.assert_allclose(f12, BMODES_OUT[name], rtol=6e-5)  # 5 printed digits
        fine = [
            peer(write_cert_deck(tmp_path, f"{name}_{n}", mesh=even(n), **kw)) for n in (192, 384)
        ]
        np.testing.assert_allclose(fine[0], fine[1], rtol=5e-4)  # pybmodes converged
        error = f12 * hz / fine[1] - 1
        print(name, "12-element mesh error vs converged:", np.round(error, 4))
        assert np.all(np.abs(error[:5]) > 5e-3) and np.all(np.abs(error) < 6e-2)


@pytest.mark.peer
def test_certification_blade_with_cg_offsets_matches_pybmodes_converged(tmp_path):
    """The rotating certification blade with its c.g. offsets (up to 0.22 m),
    converged against converged. The shear-centre offsets are set to zero on
    both sides (BModes does not twist the section about its shear centre;
    ours does: the full deck's difference is measured below)."""
    pytest.importorskip("pybmodes")
    bmi = write_cert_deck(tmp_path, "nosc", sc=False, mesh=even(384))
    theirs = peer(bmi)
    np.testing.assert_allclose(
        theirs, peer(write_cert_deck(tmp_path, "nosc192", sc=False, mesh=even(192))), rtol=5e-4
    )
    mine = ours(bmi, 60.0, (20, 20, 20))
    # Our own convergence at (20, 20, 20) shapes: the change from (14, 14, 8).
    own = np.max(np.abs(ours(bmi, 60.0, (14, 14, 8)) / mine - 1))
    assert own < 1.5e-3
    gap = mine / theirs - 1
    print("c.g. offsets kept, ours / pybmodes - 1:", np.round(gap, 5))
    # Each side's residual discretization error (ours below its last
    # change, pybmodes' 5e-4) bounds the gap, but for the torsion-dominated
    # sixth mode, where pybmodes' own torsion error on this blade (its
    # rigidity falls 140-fold over the inner fifth) is larger: measured
    # against the torsion FE model written here (test below), 1.9e-3.
    bending = [0, 1, 2, 3, 4, 6, 7]
    assert np.max(np.abs(gap[bending])) < own + 5e-4
    assert abs(gap[5]) < own + pybmodes_torsion_error(tmp_path)
    # The offsets move the modes the same way in both programs.
    no_cg = rm.Rotor.from_bmodes(bmi, modes=(20, 20, 20), ignore=("cg_offst",))
    shift_ours = mine / np.asarray(no_cg.modes(rpm=60.0).frequency[:8]) - 1
    txt = bmi.with_name("nosc_sec.dat").read_text().splitlines()
    rows = [" ".join(r.split()[:10] + ["0", "0", "0"]) for r in txt[5:]]
    bare_sec = bmi.with_name("bare_sec.dat")
    bare_sec.write_text("\n".join(txt[:5] + rows) + "\n")
    bare = bmi.with_name("bare.bmi")
    bare.write_text(bmi.read_text().replace("'nosc_sec.dat'", "'bare_sec.dat'"))
    shift_theirs = theirs / peer(bare) - 1
    print(
        "shift by the c.g. offsets, ours / pybmodes:",
        np.round(shift_ours, 4),
        np.round(shift_theirs, 4),
    )
    assert np.max(np.abs(shift_ours)) > 1e-2  # the offsets matter
    np.testing.assert_allclose(shift_ours[bending], shift_theirs[bending], atol=2 * (own + 5e-4))


@pytest.mark.peer
def test_certification_blade_with_tip_mass_matches_pybmodes_converged(tmp_path):
    """Test02's tip mass with its rotary inertias and chordwise offset,
    nonrotating (BModes leaves the tip mass out of the centrifugal force).
    BModes reads a blade's ``cm_axial`` line as the chordwise offset, so
    pybmodes is given the offset there."""
    pytest.importorskip("pybmodes")
    mine_deck = write_cert_deck(tmp_path, "tip", sc=False, rpm=0.0, tip=TIP02, mesh=even(384))
    swapped = {**TIP02, "cm_loc": 0.0, "cm_axial": TIP02["cm_loc"]}
    theirs_deck = write_cert_deck(tmp_path, "tipp", sc=False, rpm=0.0, tip=swapped, mesh=even(384))
    theirs = peer(theirs_deck)
    coarse = write_cert_deck(tmp_path, "tipp192", sc=False, rpm=0.0, tip=swapped, mesh=even(192))
    np.testing.assert_allclose(theirs, peer(coarse), rtol=5e-4)
    mine = ours(mine_deck, 0.0, (20, 20, 20))
    own = np.max(np.abs(ours(mine_deck, 0.0, (14, 14, 8)) / mine - 1))
    assert own < 1.5e-3
    gap = mine / theirs - 1
    print("tip mass, ours / pybmodes - 1:", np.round(gap, 5))
    bending = [0, 1, 2, 3, 4, 6, 7]
    assert np.max(np.abs(gap[bending])) < own + 5e-4
    assert abs(gap[5]) < own + pybmodes_torsion_error(tmp_path)  # as above


@pytest.mark.peer
def test_full_certification_deck_differs_from_pybmodes_by_the_shear_centre_only(tmp_path):
    """With the shear-centre offsets kept, the two models differ (ours twists
    the section about the shear centre, BModes couples it to stretching):
    measured here, and zeroing them closes the gap (previous tests)."""
    pytest.importorskip("pybmodes")
    bmi = write_cert_deck(tmp_path, "full", mesh=even(384))
    gap = ours(bmi, 60.0, (20, 20, 12)) / peer(bmi) - 1
    print("full deck (shear-centre offsets kept), ours / pybmodes - 1:", np.round(gap, 4))
    assert np.max(np.abs(gap)) > 5e-3
    assert np.max(np.abs(gap)) < 3e-2


def torsion_fe(n=2000):
    """First torsion frequency (rad/s) of the nonrotating certification
    blade without offsets: -(GJ φ')' = ω² I_p φ, clamped-free, on linear
    elements (the stations among the nodes, 4-point Gauss on the linearly
    interpolated GJ and I_p = flp_iner + edge_iner), written here."""
    from scipy.linalg import eigh

    x, gj, ip = CERT_SECTIONS[:, 0] * 33.25, CERT_SECTIONS[:, 7], CERT_SECTIONS[:, 3:5].sum(1)
    nodes = np.unique(np.concatenate([np.linspace(0.0, 33.25, n + 1), x]))
    k, m = np.zeros((nodes.size,) * 2), np.zeros((nodes.size,) * 2)
    xi, wt = np.polynomial.legendre.leggauss(4)
    for e, (a, b) in enumerate(zip(nodes[:-1], nodes[1:], strict=True)):
        h = b - a
        for q, w in zip(xi, wt, strict=True):
            s = a + (q + 1) * h / 2
            shape, slope = np.array([b - s, s - a]) / h, np.array([-1.0, 1.0]) / h
            k[e : e + 2, e : e + 2] += w * h / 2 * np.interp(s, x, gj) * np.outer(slope, slope)
            m[e : e + 2, e : e + 2] += w * h / 2 * np.interp(s, x, ip) * np.outer(shape, shape)
    return float(np.sqrt(eigh(k[1:, 1:], m[1:, 1:], eigvals_only=True, subset_by_index=[0, 0])[0]))


def bare_deck(tmp_path, name):
    """The certification deck, nonrotating, without offsets."""
    bmi = write_cert_deck(tmp_path, name, sc=False, rpm=0.0, mesh=even(384))
    sec = bmi.with_name(f"{name}_sec.dat")
    txt = sec.read_text().splitlines()
    sec.write_text("\n".join(txt[:5] + [" ".join(r.split()[:10] + ["0"] * 3) for r in txt[5:]]))
    return bmi


def pybmodes_torsion_error(tmp_path):
    f = peer(bare_deck(tmp_path, "bare_torsion"))
    return float(np.min(np.abs(f / torsion_fe() - 1)))


@pytest.mark.peer
def test_torsion_of_the_certification_blade_against_a_torsion_fe_model(tmp_path):
    """Without offsets and nonrotating the torsion mode is uncoupled: ours
    and pybmodes against the torsion FE model written here (converged:
    1000 and 2000 elements agree to 1e-5)."""
    exact = torsion_fe()
    assert abs(torsion_fe(1000) / exact - 1) < 1e-5
    bmi = bare_deck(tmp_path, "bare")
    f = ours(bmi, 0.0, (20, 20, 20))
    mine = f[np.argmin(np.abs(f / exact - 1))]
    print("torsion FE", exact / 2 / np.pi, "Hz; ours - 1:", mine / exact - 1)
    print("pybmodes - 1:", pybmodes_torsion_error(tmp_path))
    assert abs(mine / exact - 1) < 3e-4
    assert pybmodes_torsion_error(tmp_path) < 2.5e-3


# --- Dokumaci's exact solution, written here --------------------------------

# E. Dokumaci, "An exact solution for coupled bending and torsion vibrations
# of uniform beams having single cross-sectional symmetry", J. Sound Vib.
# 119 (1987) 443-449: a clamped-free uniform beam, c.g. x_a ahead of the
# elastic axis, EI w'''' = ω² m (w + x_a φ), -GJ φ'' = ω² (m x_a w + I_a φ).
L, M, EI, GJ, I_A, X_A, I_CC = 6.0, 10.0, 2e5, 5e4, 0.5, 0.1, 0.05


def dokumaci(n, top=300.0):
    def det(w):
        a = np.zeros((6, 6))  # state (w, w', w'', w''', φ, φ')
        a[0, 1] = a[1, 2] = a[2, 3] = a[4, 5] = 1.0
        a[3, 0], a[3, 4] = w * w * M / EI, w * w * M * X_A / EI
        a[5, 0], a[5, 4] = -w * w * M * X_A / GJ, -w * w * I_A / GJ
        y = expm(a * L)[:, [2, 3, 5]]  # clamped root: w'', w''', φ' free
        return np.linalg.det(y[[2, 3, 5], :])  # free tip: w'' = w''' = φ' = 0

    grid = np.linspace(1.0, top, 3000)
    d = [det(w) for w in grid]
    roots = [
        brentq(det, a, b, xtol=1e-12)
        for a, b, da, db in zip(grid[:-1], grid[1:], d[:-1], d[1:], strict=True)
        if da * db < 0
    ]
    return np.array(roots[:n])


def test_cg_and_shear_offsets_match_dokumaci_exact_solution():
    exact = dokumaci(5)
    # Uncoupled bending 13.8, 86.6, 242 rad/s, torsion 82.8, 248: the
    # coupling moves the second bending mode by more than 5 %.
    assert abs(exact[2] / 86.6 - 1) > 0.05
    for sc in (0.0, 0.3, -0.2):
        # Described from a reference axis sc behind the elastic axis: the
        # c.g. at sc + x_a, the inertias about the reference axis.
        i_ref = I_A - M * X_A**2 + M * (sc + X_A) ** 2
        kw = dict(radius=L, attachment=0.0, mass=M, i_yy=I_CC, i_zz=i_ref - I_CC)
        kw |= dict(ei_flap=EI, ei_lag=1e10, gj=GJ, modes=(2, 16, 16))
        blade = rm.Blade.uniform(**kw, cg_offset=sc + X_A, shear_offset=sc)
        f = np.asarray(rm.Rotor(blade).modes(rpm=0.0).frequency[:5])
        np.testing.assert_allclose(f, exact, rtol=2e-5)
        bare = rm.Blade.uniform(**{**kw, "i_zz": I_A - I_CC})
        fb = np.asarray(rm.Rotor(bare).modes(rpm=0.0).frequency[:5])
        assert np.max(np.abs(fb / exact - 1)) > 1e-2  # the offsets matter


def test_offsets_as_tables_and_point_mass_dicts():
    span = np.linspace(0.0, 6.0, 7)
    kw = dict(radius=6.0, attachment=0.0, span=span, mass=np.full(7, 10.0))
    kw |= dict(i_yy=np.full(7, 0.05), i_zz=np.full(7, 0.5), ei_flap=np.full(7, 2e5))
    kw |= dict(ei_lag=np.full(7, 1e7), gj=np.full(7, 5e4))
    b = rm.Blade(
        **kw,
        cg_offset=np.linspace(0, 0.1, 7),
        tension_offset=0.02,
        point_masses=[{"s": 6.0, "mass": 2.0, "chordwise": 0.05, "inertia": (0.1, 0.2, 0.3)}],
    )
    s = b.sections
    np.testing.assert_allclose(s["cg_offset"], np.linspace(0, 0.1, 7))
    np.testing.assert_array_equal(s["tension_offset"], 0.02)
    assert np.all(np.isinf(s["ea"]))
    assert b.point_masses[0]["inertia"] == (0.1, 0.2, 0.3)
    with pytest.raises(rm.InputError, match="point_masses\\[0\\]"):
        rm.Blade(**kw, point_masses=[{"s": 6.0, "mass": 2.0, "offset": 0.1}])


# --- ElastoDyn blade files with FAST v7's property columns -------------------


def elastodyn_v7(tmp_path, flp_cg=None, ea_unit="(N)"):
    """The NREL 5-MW ElastoDyn blade file pybmodes ships, with FAST v7's
    torsion, axial, inertia and offset columns added (values made up here,
    scaled from the file's own stiffnesses)."""
    pybmodes = pytest.importorskip("pybmodes")
    src = (
        pathlib.Path(pybmodes.__file__).parent
        / "_examples/reference_decks/nrel5mw_land/NRELOffshrBsline5MW_Blade.dat"
    )
    lines = src.read_text().splitlines()
    head = next(i for i, x in enumerate(lines) if x.split()[:1] == ["BlFract"])
    n = int(lines[3].split()[0])
    names = ["GJStff", "EAStff", "FlpIner", "EdgIner", "EdgcgOf", "EdgEAOf", "FlpcgOf"]
    units = ["(Nm^2)", ea_unit, "(kg-m)", "(kg-m)", "(m)", "(m)", "(m)"]
    lines[head] += "  " + "  ".join(names)
    lines[head + 1] += "  " + "  ".join(units)
    rows = []
    for i in range(n):
        t = [float(x) for x in lines[head + 2 + i].split()]
        frac, mass, flp, edg = t[0], t[2], t[3], t[4]
        cg = 0.0 if flp_cg is None or i not in flp_cg else 0.01
        extra = (0.2 * flp, 50.0 * edg / 4.0, 0.02 * mass, 0.3 * mass, 0.1 * (1 - frac), 0.02, cg)
        rows.append(extra)
        lines[head + 2 + i] += "  " + "  ".join(f"{x:.6e}" for x in extra)
    path = tmp_path / "blade_v7.dat"
    path.write_text("\n".join(lines) + "\n")
    return path, np.array(rows), head


def test_elastodyn_v7_columns_are_read_by_default(tmp_path):
    path, rows, _ = elastodyn_v7(tmp_path)
    damping = ("BldFlDmp(1)", "BldFlDmp(2)", "BldEdDmp(1)")
    blade = rm.Blade.from_elastodyn(path, radius=63.0, attachment=1.5, ignore=damping)
    s = blade.sections
    for key, col in (("gj", 0), ("ea", 1), ("i_yy", 2), ("i_zz", 3), ("cg_offset", 4)):
        np.testing.assert_allclose(s[key], rows[:, col], rtol=1e-6)
    # ElastoDyn's elastic axis is both the shear and the tension centre.
    np.testing.assert_allclose(s["shear_offset"], rows[:, 5], rtol=1e-6)
    np.testing.assert_allclose(s["tension_offset"], rows[:, 5], rtol=1e-6)
    with pytest.raises(rm.InputError, match="given twice"):
        rm.Blade.from_elastodyn(path, radius=63.0, attachment=1.5, gj=1e6, ignore=damping)


def test_elastodyn_refusals_come_in_one_error(tmp_path):
    path, _, head = elastodyn_v7(tmp_path, flp_cg={3, 7})
    with pytest.raises(rm.InputError) as e:
        rm.Blade.from_elastodyn(path, radius=63.0, attachment=1.5)
    got = [(r["field"], r["line"]) for r in e.value.refused]
    assert got == [
        ("BldFlDmp(1)", 5),
        ("BldFlDmp(2)", 6),
        ("BldEdDmp(1)", 7),
        ("FlpcgOf", head + 2 + 3 + 1),
        ("FlpcgOf", head + 2 + 7 + 1),
    ]
    assert all(str(path) == r["file"] for r in e.value.refused)


def test_elastodyn_v7_units_are_checked(tmp_path):
    path, _, head = elastodyn_v7(tmp_path, ea_unit="(lbf)")
    with pytest.raises(rm.InputError) as e:
        rm.Blade.from_elastodyn(path, radius=63.0, attachment=1.5)
    assert (e.value.field, e.value.line) == ("EAStff", head + 2)


def test_offsets_and_tip_geometry_round_trip_through_toml(tmp_path):
    kw = dict(radius=6.0, attachment=0.3, mass=10.0, i_yy=0.05, i_zz=0.5)
    kw |= dict(ei_flap=2e5, ei_lag=1e7, gj=5e4, modes=(3, 3, 2))
    tip = {"s": 5.7, "mass": 2.0, "chordwise": 0.05, "normal": 0.01, "axial": 0.1}
    tip["inertia"] = (0.1, 0.2, 0.3)
    blade = rm.Blade.uniform(
        **kw, cg_offset=0.1, tension_offset=0.02, shear_offset=-0.03, ea=1e9, point_masses=[tip]
    )
    rotor = rm.Rotor(blade)
    path = tmp_path / "r.toml"
    path.write_text(rotor.to_toml())
    text = path.read_text()
    for key in ("cg_offset", "tension_offset", "shear_offset", "ea", "chordwise", "inertia"):
        assert key in text
    back = rm.load(path)
    for key in ("cg_offset", "tension_offset", "shear_offset", "ea"):
        np.testing.assert_allclose(back.blade.sections[key], blade.sections[key])
    assert back.blade.point_masses == blade.point_masses
    np.testing.assert_allclose(
        back.modes(rpm=300.0).frequency, rotor.modes(rpm=300.0).frequency, rtol=1e-12
    )

//! The results of `GroundResonance.modes` and `GroundResonance.coleman`
//! (docs/theory.md §7) as typed results holding numpy arrays made once,
//! here, the fixed-frame images `|ω ± Ω|` among them; the Coleman diagram's
//! figure is `rotormodes.plot.coleman`.

use numpy::ndarray::Array2;
use numpy::{Complex64, IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

use super::convert::vec1;
use super::pycall::{call, kwargs, repr_of};
use crate::ground_resonance::{Coleman as CoreColeman, GrModes};

fn grid<'py>(py: Python<'py>, v: &[Vec<f64>]) -> Py<PyArray2<f64>> {
    let (r, c) = (v.len(), v.first().map_or(0, |x| x.len()));
    Array2::from_shape_fn((r, c), |(i, j)| v[i][j]).into_pyarray(py).unbind()
}

fn ints<'py>(py: Python<'py>, v: &[usize]) -> Py<PyArray1<i64>> {
    v.iter().map(|&x| x as i64).collect::<Vec<_>>().into_pyarray(py).unbind()
}

/// Fixed-frame modes at one speed, sorted by frequency (real roots first).
///
/// ``frequency`` is the damped frequency ``Im λ`` (rad/s) in the fixed
/// frame, ``damping_ratio`` ``−Re λ/|λ|``, ``real_part`` ``Re λ`` (1/s, > 0
/// grows), ``kind`` one of "regressing lag", "progressing lag", "hub x",
/// "hub y", "collective lag", "reactionless lag"; ``labels`` are unique
/// (blade mode number, harmonic); ``stable`` is ``Re λ ≤ tolerance``.
/// ``blade`` is the rotating-frame blade model the modes were built from.
/// ``rpm`` and ``omega`` (rad/s) are the rotor speed; ``eigenvalues``
/// ``λ`` (1/s) the fixed-frame roots; ``blade_mode`` and ``harmonic`` each
/// mode's blade mode (from 1; 0 for a hub mode) and multiblade harmonic
/// (0 collective, 1 cyclic, the reactionless ones above); ``tolerance``
/// (1/s) the stability threshold.
#[pyclass(frozen, module = "rotormodes._core")]
pub struct GroundResonanceModes {
    /// The mode [`GrModes::least_damped`] picks.
    least: Option<usize>,
    rpm: f64,
    omega: f64,
    tolerance: f64,
    eigenvalues: Py<PyAny>,
    frequency: Py<PyArray1<f64>>,
    damping: Vec<f64>,
    damping_ratio: Py<PyArray1<f64>>,
    real_part: Py<PyArray1<f64>>,
    stable: Vec<bool>,
    stable_array: Py<PyAny>,
    kind: Vec<String>,
    labels: Vec<String>,
    blade_mode: Py<PyArray1<i64>>,
    harmonic: Py<PyArray1<i64>>,
    blade: Py<PyDict>,
    table: String,
}

impl GroundResonanceModes {
    pub(crate) fn new(py: Python<'_>, m: &GrModes, blade: Bound<'_, PyDict>) -> GroundResonanceModes {
        let ev: Vec<Complex64> = m.modes.iter().map(|x| Complex64::new(x.eigenvalue.re, x.eigenvalue.im)).collect();
        let damping = m.damping_ratio();
        let stable = m.stable();
        let of = |f: &dyn Fn(&crate::ground_resonance::GrMode) -> usize| m.modes.iter().map(f).collect::<Vec<_>>();
        let least = m.least_damped().and_then(|(_, x)| m.modes.iter().position(|y| std::ptr::eq(x, y)));
        GroundResonanceModes {
            least,
            rpm: m.rpm,
            omega: m.omega,
            tolerance: m.tolerance,
            eigenvalues: ev.into_pyarray(py).into_any().unbind(),
            frequency: vec1(py, m.frequency()).unbind(),
            damping_ratio: vec1(py, damping.clone()).unbind(),
            damping,
            real_part: vec1(py, m.real_part()).unbind(),
            stable_array: stable.clone().into_pyarray(py).into_any().unbind(),
            stable,
            kind: m.modes.iter().map(|x| x.kind.name().to_string()).collect(),
            labels: m.modes.iter().map(|x| x.label.clone()).collect(),
            blade_mode: ints(py, &of(&|x| x.blade_mode)),
            harmonic: ints(py, &of(&|x| x.harmonic)),
            blade: blade.unbind(),
            table: m.table(),
        }
    }
}

#[pymethods]
impl GroundResonanceModes {
    /// Rotor speed (rpm).
    #[getter]
    fn rpm(&self) -> f64 {
        self.rpm
    }
    /// Rotor speed Ω (rad/s).
    #[getter]
    fn omega(&self) -> f64 {
        self.omega
    }
    /// The fixed-frame roots ``λ`` (1/s).
    #[getter]
    fn eigenvalues<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.eigenvalues.bind(py).clone()
    }
    /// Damped frequencies ``Im λ`` in the fixed frame (rad/s).
    #[getter]
    fn frequency<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.frequency.bind(py).clone()
    }
    /// Damping ratios ``−Re λ/|λ|``.
    #[getter]
    fn damping_ratio<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.damping_ratio.bind(py).clone()
    }
    /// Real parts ``Re λ`` (1/s, > 0 grows).
    #[getter]
    fn real_part<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.real_part.bind(py).clone()
    }
    /// Whether each mode is stable (``Re λ ≤ tolerance``).
    #[getter]
    fn stable<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.stable_array.bind(py).clone()
    }
    /// Each mode's character ("regressing lag", "hub x", ...).
    #[getter]
    fn kind(&self) -> Vec<String> {
        self.kind.clone()
    }
    /// Unique labels (blade mode number, harmonic).
    #[getter]
    fn labels(&self) -> Vec<String> {
        self.labels.clone()
    }
    /// Each mode's blade mode (from 1; 0 for a hub mode).
    #[getter]
    fn blade_mode<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        self.blade_mode.bind(py).clone()
    }
    /// Each mode's multiblade harmonic (0 collective, 1 cyclic, above: reactionless).
    #[getter]
    fn harmonic<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        self.harmonic.bind(py).clone()
    }
    /// The stability threshold on ``Re λ`` (1/s).
    #[getter]
    fn tolerance(&self) -> f64 {
        self.tolerance
    }
    /// The rotating-frame blade model the modes were built from (as
    /// ``GroundResonance.blade_model``).
    #[getter]
    fn blade<'py>(&self, py: Python<'py>) -> Bound<'py, PyDict> {
        self.blade.bind(py).clone()
    }
    /// True when every mode is stable.
    #[getter]
    fn is_stable(&self) -> bool {
        self.stable.iter().all(|&s| s)
    }
    /// A printable table of the modes.
    fn table(&self) -> String {
        self.table.clone()
    }
    /// The label and damping ratio of the least damped mode of those
    /// ground resonance is about (the hub's and the blades' lag modes) or of
    /// any unstable one: a flap or torsion blade mode kept for its coupling
    /// keeps its own structural damping, which no lag damper sets
    /// (docs/theory.md §7, "Blade modes").
    fn least_damped(&self) -> PyResult<(String, f64)> {
        let j = self.least.ok_or_else(|| super::InputError::new_err("no modes: nothing is least damped"))?;
        Ok((self.labels[j].clone(), self.damping[j]))
    }
    fn __len__(&self) -> usize {
        self.kind.len()
    }
    /// Pickling: the arrays and names as they are.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyTuple>,))> {
        let (py, m) = (slf.py(), slf.get());
        let scalars = (m.rpm, m.omega, m.tolerance, m.table.clone(), m.least);
        let arrays = (&m.eigenvalues, &m.frequency, &m.damping_ratio, &m.real_part, &m.stable_array);
        let more = (&m.blade_mode, &m.harmonic, &m.blade, m.damping.clone(), m.stable.clone());
        let state = (scalars, arrays, more, (m.kind.clone(), m.labels.clone())).into_pyobject(py)?;
        Ok((slf.get_type().getattr("_from_state")?, (state,)))
    }
    /// Rebuilds pickled modes.
    #[staticmethod]
    #[allow(clippy::type_complexity)]
    fn _from_state(
        state: (
            (f64, f64, f64, String, Option<usize>),
            (Py<PyAny>, Py<PyArray1<f64>>, Py<PyArray1<f64>>, Py<PyArray1<f64>>, Py<PyAny>),
            (Py<PyArray1<i64>>, Py<PyArray1<i64>>, Py<PyDict>, Vec<f64>, Vec<bool>),
            (Vec<String>, Vec<String>),
        ),
    ) -> GroundResonanceModes {
        let (
            (rpm, omega, tolerance, table, least),
            (eigenvalues, frequency, damping_ratio, real_part, stable_array),
            more,
            names,
        ) = state;
        let (blade_mode, harmonic, blade, damping, stable) = more;
        let (kind, labels) = names;
        GroundResonanceModes {
            least,
            rpm,
            omega,
            tolerance,
            eigenvalues,
            frequency,
            damping,
            damping_ratio,
            real_part,
            stable,
            stable_array,
            kind,
            labels,
            blade_mode,
            harmonic,
            blade,
            table,
        }
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        let fields = ["rpm", "omega", "eigenvalues", "frequency", "damping_ratio", "real_part", "stable"];
        let more = ["kind", "labels", "blade_mode", "harmonic", "tolerance"];
        repr_of(slf.as_any(), "GroundResonanceModes", &[&fields[..], &more[..]].concat())
    }
}

/// Fixed-frame modes of the coupled rotor-hub system tracked over rotor
/// speed, with the unstable speed bands.
///
/// Arrays are (rpm x curve): ``frequency`` ``Im λ`` (rad/s),
/// ``damping_ratio``, ``real_part`` ``Re λ`` (1/s). Curves are the modes at
/// the reference speed (the speed with the fewest real roots, the highest
/// of those), followed by their character (kinetic-energy shares) and,
/// where two modes share it, their shapes; ``labels`` names them there,
/// ``labels_at`` at every speed. ``rotating`` (rpm x blade mode) is each
/// blade mode's rotating-frame damped frequency, whose fixed-frame images
/// are ``|ω ± Ω|``; ``hub_frequencies`` the uncoupled ``√(k/M)`` in x and y
/// with the blades' mass. ``bands`` holds each unstable band with its
/// edges (rpm, refined), worst speed, growth rate and unstable modes.
/// ``rpm`` are the speeds (rpm); ``kind`` each curve's character ("hub x",
/// "regressing lag", ...); ``blade_mode``, ``harmonic`` and ``blade_kind``
/// each curve's blade mode (from 1; 0 for hub), multiblade harmonic and the blade
/// mode's name; ``reference`` the index of the reference speed;
/// ``blades`` the number of blades. ``left_out`` (rpm x blade mode) is
/// what each blade mode's real shape leaves out of its complex mode, and
/// ``warnings`` names each blade mode where that passes 0.01 (near a
/// flap-lag veer the coupled modes there are approximate; also issued as
/// warnings by :meth:`GroundResonance.coleman`). ``represented`` (per rpm)
/// is the fraction of the in-plane first moment of the blade's modes below
/// 3/rev the kept blade modes carry; a warning names the speed where it
/// falls below 0.9. The same blade modes are kept at every speed: those up
/// to the ``blade_modes``-th lag mode at the speed that keeps the most (a
/// flap mode below the lag mode, as at a flap-lag veer, kept with it).
#[pyclass(frozen, module = "rotormodes._core")]
pub struct Coleman {
    c: CoreColeman,
    rpm: Py<PyArray1<f64>>,
    omega: Py<PyArray1<f64>>,
    frequency: Py<PyArray2<f64>>,
    damping_ratio: Py<PyArray2<f64>>,
    real_part: Py<PyArray2<f64>>,
    labels_at: Py<PyList>,
    blade_mode: Py<PyArray1<i64>>,
    harmonic: Py<PyArray1<i64>>,
    rotating: Py<PyArray2<f64>>,
    left_out: Py<PyArray2<f64>>,
    regressing: Py<PyArray2<f64>>,
    progressing: Py<PyArray2<f64>>,
    bands: Py<PyList>,
}

impl Coleman {
    pub(crate) fn new(py: Python<'_>, c: CoreColeman) -> PyResult<Coleman> {
        let bands = PyList::empty(py);
        for b in &c.bands {
            let e = PyDict::new(py);
            e.set_item("lo", b.lo)?;
            e.set_item("hi", b.hi)?;
            e.set_item("open_lo", b.open_lo)?;
            e.set_item("open_hi", b.open_hi)?;
            e.set_item("worst_rpm", b.worst_rpm)?;
            e.set_item("max_real_part", b.max_real_part)?;
            e.set_item("modes", b.modes.clone())?;
            bands.append(e)?;
        }
        let (regressing, progressing) = c.images();
        Ok(Coleman {
            rpm: vec1(py, c.rpm.clone()).unbind(),
            omega: vec1(py, c.omega()).unbind(),
            frequency: grid(py, &c.frequency),
            damping_ratio: grid(py, &c.damping_ratio),
            real_part: grid(py, &c.real_part),
            labels_at: PyList::new(py, c.label_at.clone())?.unbind(),
            blade_mode: ints(py, &c.blade_mode),
            harmonic: ints(py, &c.harmonic),
            rotating: grid(py, &c.rotating),
            left_out: grid(py, &c.left_out),
            regressing: grid(py, &regressing),
            progressing: grid(py, &progressing),
            bands: bands.unbind(),
            c,
        })
    }
}

#[pymethods]
impl Coleman {
    /// Rotor speeds (rpm).
    #[getter]
    fn rpm<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.rpm.bind(py).clone()
    }
    /// Damped frequencies ``Im λ`` in the fixed frame (rad/s; rpm x curve).
    #[getter]
    fn frequency<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.frequency.bind(py).clone()
    }
    /// Damping ratios ``−Re λ/|λ|`` (rpm x curve).
    #[getter]
    fn damping_ratio<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.damping_ratio.bind(py).clone()
    }
    /// Real parts ``Re λ`` (1/s; rpm x curve).
    #[getter]
    fn real_part<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.real_part.bind(py).clone()
    }
    /// Each curve's character at the reference speed ("hub x", "regressing lag", ...).
    #[getter]
    fn kind(&self) -> Vec<&'static str> {
        self.c.kinds.iter().map(|k| k.name()).collect()
    }
    /// Each curve's label at the reference speed.
    #[getter]
    fn labels(&self) -> Vec<String> {
        self.c.labels.clone()
    }
    /// Each curve's label at every speed.
    #[getter]
    fn labels_at<'py>(&self, py: Python<'py>) -> Bound<'py, PyList> {
        self.labels_at.bind(py).clone()
    }
    /// Each curve's blade mode (from 1; 0 for hub).
    #[getter]
    fn blade_mode<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        self.blade_mode.bind(py).clone()
    }
    /// Each curve's multiblade harmonic.
    #[getter]
    fn harmonic<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        self.harmonic.bind(py).clone()
    }
    /// Each blade mode's rotating-frame damped frequency (rad/s; rpm x blade mode).
    #[getter]
    fn rotating<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.rotating.bind(py).clone()
    }
    /// The blade modes' names at the reference speed.
    #[getter]
    fn blade_kind(&self) -> Vec<String> {
        self.c.blade_names.clone()
    }
    /// Uncoupled hub frequencies ``√(k/M)`` in x and y with the blades' mass (rad/s).
    #[getter]
    fn hub_frequencies(&self) -> (f64, f64) {
        self.c.hub_frequencies
    }
    /// Each unstable band: ``lo``, ``hi`` (rpm, refined), ``open_lo``,
    /// ``open_hi``, ``worst_rpm``, ``max_real_part`` (1/s), ``modes``.
    #[getter]
    fn bands<'py>(&self, py: Python<'py>) -> Bound<'py, PyList> {
        self.bands.bind(py).clone()
    }
    /// The index of the reference speed.
    #[getter]
    fn reference(&self) -> usize {
        self.c.reference
    }
    /// The number of blades.
    #[getter]
    fn blades(&self) -> usize {
        self.c.blades
    }
    /// What each blade mode's real shape leaves out of its complex mode (rpm x blade mode).
    #[getter]
    fn left_out<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.left_out.bind(py).clone()
    }
    /// The blade modes whose real shape leaves out more than 0.01
    /// somewhere, and the speed where the kept blade modes represent least
    /// if less than 0.9.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.c.warnings.clone()
    }
    /// The fraction of the in-plane first moment of the blade's modes below
    /// 3/rev the kept blade modes carry, per speed.
    #[getter]
    fn represented<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py, self.c.represented.clone())
    }
    /// Rotor speeds (rad/s).
    #[getter]
    fn omega<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.omega.bind(py).clone()
    }
    /// The unstable speed bands ``(lo, hi)`` (rpm). A band that reaches
    /// an end of the speed range stops there (``bands[i]["open_lo"]``,
    /// ``["open_hi"]``).
    #[getter]
    fn unstable_bands(&self) -> Vec<(f64, f64)> {
        self.c.bands.iter().map(|b| (b.lo, b.hi)).collect()
    }
    /// True when no band was found.
    #[getter]
    fn stable(&self) -> bool {
        self.c.bands.is_empty()
    }
    /// The fixed-frame images of the rotating-frame lag frequencies:
    /// ``|ω − Ω|`` (regressing) and ``ω + Ω`` (progressing), rpm x blade mode (rad/s).
    fn images<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, [self.regressing.bind(py), self.progressing.bind(py)])
    }
    /// Header and rows for a CSV: one row per rpm (frequencies, damping
    /// ratios, real parts of every curve).
    fn rows(&self) -> (Vec<String>, Vec<Vec<f64>>) {
        let l = &self.c.labels;
        let mut header = vec!["rpm".to_string()];
        header.extend(l.iter().map(|k| format!("{k} (rad/s)")));
        header.extend(l.iter().map(|k| format!("{k} zeta")));
        header.extend(l.iter().map(|k| format!("{k} Re (1/s)")));
        let c = &self.c;
        let body = (0..c.rpm.len())
            .map(|i| {
                [vec![c.rpm[i]], c.frequency[i].clone(), c.damping_ratio[i].clone(), c.real_part[i].clone()].concat()
            })
            .collect();
        (header, body)
    }
    /// A Coleman diagram: fixed-frame frequencies ``Im λ`` against rotor
    /// speed, the unstable bands shaded, the rotating-frame lag
    /// frequencies' fixed-frame images ``|ω ± Ω|`` dashed (``images``) and
    /// the uncoupled hub frequencies dotted (``hub_lines``). ``damping``
    /// adds a panel below with the real parts ``Re λ`` (1/s; ``ax`` is then
    /// a pair of axes if given). ``max_frequency`` (rad/s) crops the
    /// frequency axis (default: the hub-coupled group); ``title``: the
    /// axes title. The legends stand outside the axes (the
    /// damping panel has its own); the hub labels are placed clear of the
    /// curves, one for equal hub frequencies (:func:`rotormodes.plot.coleman`).
    /// Returns the frequency axes.
    #[pyo3(signature = (ax=None, damping=None, title=None, images=None, hub_lines=None, max_frequency=None))]
    #[pyo3(
        text_signature = "($self, ax=None, damping=True, title=None, images=True, hub_lines=True, max_frequency=None)"
    )]
    fn plot<'py>(
        slf: &Bound<'py, Self>,
        ax: Option<&Bound<'py, PyAny>>,
        damping: Option<&Bound<'py, PyAny>>,
        title: Option<&Bound<'py, PyAny>>,
        images: Option<&Bound<'py, PyAny>>,
        hub_lines: Option<&Bound<'py, PyAny>>,
        max_frequency: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        let kw = kwargs!(py, ax, damping, title, images, hub_lines, max_frequency);
        call(py, "plot", "coleman", (slf,), Some(&kw))
    }
    /// Pickling: the core's data; the arrays are made again.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (ColemanState,))> {
        Ok((slf.get_type().getattr("_from_state")?, (coleman_state(&slf.get().c),)))
    }
    /// Rebuilds a pickled diagram.
    #[staticmethod]
    fn _from_state(py: Python<'_>, state: ColemanState) -> PyResult<Coleman> {
        Coleman::new(py, coleman_from_state(state)?)
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        let fields = ["rpm", "frequency", "damping_ratio", "real_part", "kind", "labels"];
        let more = ["hub_frequencies", "bands", "reference", "blades"];
        repr_of(slf.as_any(), "Coleman", &[&fields[..], &more[..]].concat())
    }
}

type BandState = (f64, f64, bool, bool, f64, f64, Vec<String>);
type Grid = Vec<Vec<f64>>;
/// A [`CoreColeman`] as plain Python data (pickling), its fields in order.
type ColemanState = (
    (Vec<f64>, Vec<String>, Vec<String>, Vec<usize>, Vec<usize>, Grid),
    (Grid, Grid, Vec<Vec<String>>, Grid, Vec<String>, (f64, f64)),
    (Vec<BandState>, usize, usize, Grid, Vec<String>, Vec<f64>),
);

fn coleman_state(c: &CoreColeman) -> ColemanState {
    let c = c.clone();
    let kinds = c.kinds.iter().map(|k| k.name().to_string()).collect();
    let bands = c
        .bands
        .into_iter()
        .map(|b| (b.lo, b.hi, b.open_lo, b.open_hi, b.worst_rpm, b.max_real_part, b.modes))
        .collect();
    (
        (c.rpm, c.labels, kinds, c.blade_mode, c.harmonic, c.frequency),
        (c.damping_ratio, c.real_part, c.label_at, c.rotating, c.blade_names, c.hub_frequencies),
        (bands, c.reference, c.blades, c.left_out, c.warnings, c.represented),
    )
}

fn coleman_from_state(s: ColemanState) -> PyResult<CoreColeman> {
    use crate::ground_resonance::{Band, GrKind};
    let ((rpm, labels, kinds, blade_mode, harmonic, frequency), second, third) = s;
    let (damping_ratio, real_part, label_at, rotating, blade_names, hub_frequencies) = second;
    let (bands, reference, blades, left_out, warnings, represented) = third;
    let all = [
        GrKind::RegressingLag,
        GrKind::ProgressingLag,
        GrKind::HubX,
        GrKind::HubY,
        GrKind::CollectiveLag,
        GrKind::ReactionlessLag,
    ];
    let kind = |n: &str| {
        all.into_iter()
            .find(|k| k.name() == n)
            .ok_or_else(|| super::InputError::new_err(format!("`kind`: {n:?} is not a ground-resonance mode kind")))
    };
    let kinds = kinds.iter().map(|n| kind(n)).collect::<PyResult<_>>()?;
    let bands = bands
        .into_iter()
        .map(|(lo, hi, open_lo, open_hi, worst_rpm, max_real_part, modes)| Band {
            lo,
            hi,
            open_lo,
            open_hi,
            worst_rpm,
            max_real_part,
            modes,
        })
        .collect();
    Ok(CoreColeman {
        rpm,
        labels,
        kinds,
        blade_mode,
        harmonic,
        frequency,
        damping_ratio,
        real_part,
        label_at,
        rotating,
        blade_names,
        hub_frequencies,
        bands,
        reference,
        blades,
        left_out,
        represented,
        warnings,
    })
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<GroundResonanceModes>()?;
    m.add_class::<Coleman>()?;
    Ok(())
}

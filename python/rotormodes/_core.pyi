"""Type stubs for the native module (PyO3). SI units throughout."""

from collections.abc import Iterable, Sequence
from os import PathLike
from pathlib import Path
from types import ModuleType
from typing import Any, final

import numpy as np
import numpy.typing as npt

from .placement import Placement
from .sensitivity import Normalized

__version__: str
# Benchmark hooks (benches/compare.py): `_bench.faer_eig(a)`, faer's bare
# eigenvalues of a square float64 matrix (complex128 array).
_bench: ModuleType
__all__ = [
    "Aerodynamics",
    "Hover",
    "HoverSweep",
    "Blade",
    "Retention",
    "Rotor",
    "Modes",
    "Campbell",
    "Sweep",
    "Solved",
    "Sensitivities",
    "EnergyByPart",
    "_GroundResonance",
    "GroundResonanceModes",
    "Coleman",
    "LagDamping",
    "paper_case",
    "_bench",
    "_placement",
    "paper_tables",
    "InputError",
    "InputTypeError",
    "SolverError",
    "PlausibilityWarning",
    "__version__",
]

_ArrayLike = npt.ArrayLike
_Modes3 = tuple[int, int, int]

class InputError(ValueError):
    field: str | None
    value: str | None
    line: int | None
    file: str | None
    # Set when one error lists several refused fields: dicts with `file`,
    # `line`, `field`, `value` and `reason`.
    refused: list[dict[str, Any]]

class InputTypeError(TypeError):
    field: str | None
    value: str | None
    line: int | None

class SolverError(RuntimeError):
    field: str | None
    value: str | None
    line: int | None

class PlausibilityWarning(UserWarning):
    field: str
    value: float
    unit: str
    usual: tuple[float, float]

@final
class Blade:
    def __new__(
        cls,
        *,
        radius: float,
        attachment: float,
        span: _ArrayLike,
        mass: _ArrayLike,
        i_yy: _ArrayLike,
        i_zz: _ArrayLike,
        ei_flap: _ArrayLike,
        ei_lag: _ArrayLike,
        gj: _ArrayLike,
        twist_deg: _ArrayLike | None = None,
        modes: _Modes3 | None = None,
        point_masses: Iterable[tuple[float, float] | dict[str, Any]] | None = None,
        basis: str | None = None,
        reference_rpm: float | None = None,
        cg_offset: _ArrayLike | None = None,
        tension_offset: _ArrayLike | None = None,
        shear_offset: _ArrayLike | None = None,
        ea: _ArrayLike | None = None,
        inertia_twist_deg: _ArrayLike | None = None,
    ) -> Blade: ...
    @staticmethod
    def uniform(
        *,
        radius: float,
        attachment: float,
        mass: float,
        i_yy: float,
        i_zz: float,
        ei_flap: float,
        ei_lag: float,
        gj: float,
        modes: _Modes3 | None = None,
        point_masses: Iterable[tuple[float, float] | dict[str, Any]] | None = None,
        basis: str | None = None,
        reference_rpm: float | None = None,
        cg_offset: float | None = None,
        tension_offset: float | None = None,
        shear_offset: float | None = None,
        ea: float | None = None,
    ) -> Blade: ...
    @staticmethod
    def from_frequencies(
        *,
        radius: float,
        attachment: float,
        mass: float,
        i_yy: float,
        i_zz: float,
        lag_rad_s: float,
        flap_rad_s: float,
        torsion_rad_s: float,
        modes: _Modes3 | None = None,
        point_masses: Iterable[tuple[float, float] | dict[str, Any]] | None = None,
        basis: str | None = None,
        reference_rpm: float | None = None,
        cg_offset: float | None = None,
        tension_offset: float | None = None,
        shear_offset: float | None = None,
        ea: float | None = None,
    ) -> Blade: ...
    @staticmethod
    def from_bmodes(
        path: str | PathLike[str],
        modes: _Modes3 | None = None,
        basis: Any = None,
        ignore: Iterable[str] = (),
    ) -> Blade: ...
    @staticmethod
    def from_elastodyn(
        path: str | PathLike[str],
        *,
        gj: _ArrayLike | None = None,
        i_yy: _ArrayLike | None = None,
        i_zz: _ArrayLike | None = None,
        radius: float | None = None,
        attachment: float | None = None,
        modes: _Modes3 | None = None,
        basis: Any = None,
        ignore: Iterable[str] = (),
    ) -> Blade: ...
    def to_bmodes(
        self, path: str | PathLike[str], rpm: float = 0.0, hub_conn: int = 1, n_el: int = 40
    ) -> Path: ...
    def cantilever_frequencies(self) -> dict[str, npt.NDArray[np.float64]]: ...
    def with_basis(
        self,
        basis: str,
        reference_rpm: float | None = None,
        reference_collective_deg: float | None = None,
        reference_coning_deg: float | None = None,
    ) -> Blade: ...
    def accuracy(
        self,
        rpm: float,
        n_modes: int | None = None,
        retention: Retention | None = None,
        collective_deg: float | None = None,
        coning_deg: float | None = None,
    ) -> dict[str, Any]: ...
    @property
    def basis(self) -> str: ...
    @property
    def reference_rpm(self) -> float | None: ...
    @property
    def reference_collective_deg(self) -> float | None: ...
    @property
    def reference_coning_deg(self) -> float | None: ...
    @property
    def sections(self) -> dict[str, npt.NDArray[np.float64]]: ...
    @property
    def point_masses(self) -> list[dict[str, Any]]: ...
    def matrices(self, collective_deg: float = 0.0, coning_deg: float = 0.0) -> dict[str, Any]: ...
    @property
    def radius(self) -> float: ...
    @property
    def attachment(self) -> float: ...
    @property
    def length(self) -> float: ...
    @property
    def modes(self) -> _Modes3: ...
    @property
    def n_dof(self) -> int: ...
    @property
    def total_mass(self) -> float: ...

@final
class Retention:
    def __init__(self) -> None: ...
    def add(self, element_type: str, /, *, name: str | None = None, **params: Any) -> Retention: ...
    @staticmethod
    def clamp() -> Retention: ...
    @staticmethod
    def clamped() -> Retention: ...
    def point(
        self,
        *,
        at: Sequence[float],
        direction: Sequence[float],
        k: float | None = None,
        c: float | None = None,
        loss_factor: float | None = None,
        name: str | None = None,
    ) -> Retention: ...
    def angular(
        self,
        dof: str,
        *,
        k: float | None = None,
        c: float | None = None,
        loss_factor: float | None = None,
        name: str | None = None,
    ) -> Retention: ...
    def root_springs(
        self,
        *,
        k_y: float | None = None,
        k_z: float | None = None,
        k_xi: float | None = None,
        k_beta: float | None = None,
        k_theta: float | None = None,
        name: str | None = None,
    ) -> Retention: ...
    def root_stiffness(self, k: _ArrayLike, *, name: str | None = None) -> Retention: ...
    def flexstrap(
        self,
        *,
        length: float,
        ei_lag: float,
        ei_flap: float,
        gj: float,
        ea: float | None = None,
        name: str | None = None,
    ) -> Retention: ...
    def flexbeam(
        self,
        *,
        span: _ArrayLike,
        ei_lag: float | _ArrayLike,
        ei_flap: float | _ArrayLike,
        gj: float | _ArrayLike,
        mass: float | _ArrayLike | None = None,
        i_yy: float | _ArrayLike | None = None,
        i_zz: float | _ArrayLike | None = None,
        twist_deg: float | _ArrayLike | None = None,
        modes: tuple[int, int, int] | None = None,
        ea: float | None = None,
        name: str | None = None,
    ) -> Retention: ...
    def hinge(
        self, *, at: float | None = None, kind: str = "both", name: str | None = None
    ) -> Retention: ...
    def pitch_link(
        self,
        *,
        k_c: float,
        e_theta: float,
        delta3_deg: float | None = None,
        hinge: float | None = None,
        name: str | None = None,
    ) -> Retention: ...
    def lag_snubber(
        self,
        *,
        k_sxi: float,
        lever: float,
        h: float,
        hinge: float | None = None,
        c: float | None = None,
        name: str | None = None,
    ) -> Retention: ...
    def flap_snubber(
        self,
        *,
        k_sbeta: float,
        lever: float,
        h: float,
        hinge: float | None = None,
        c: float | None = None,
        name: str | None = None,
    ) -> Retention: ...
    def lag_damper(
        self,
        *,
        c_xi: float,
        eps_xi: float,
        k: float | None = None,
        loss_factor: float | None = None,
        name: str | None = None,
    ) -> Retention: ...
    def mass(
        self,
        *,
        at: Sequence[float],
        mass: float,
        inertia: Sequence[float] | None = None,
        name: str | None = None,
    ) -> Retention: ...
    def with_params(self, **params: float) -> Retention: ...
    @property
    def params(self) -> dict[str, float]: ...
    @property
    def param_units(self) -> dict[str, str]: ...
    @property
    def part_names(self) -> list[str]: ...
    def to_toml(self) -> str: ...
    @staticmethod
    def from_toml(text: str) -> Retention: ...
    def __len__(self) -> int: ...

@final
class Modes:
    @property
    def frequency(self) -> npt.NDArray[np.float64]: ...
    @property
    def damped_frequency(self) -> npt.NDArray[np.float64]: ...
    @property
    def frequency_hz(self) -> npt.NDArray[np.float64]: ...
    @property
    def per_rev(self) -> npt.NDArray[np.float64] | None: ...
    @property
    def damping_ratio(self) -> npt.NDArray[np.float64]: ...
    @property
    def kind(self) -> list[str]: ...
    @property
    def eigenvalues(self) -> npt.NDArray[np.complex128]: ...
    @property
    def real_roots(self) -> npt.NDArray[np.float64]: ...
    @property
    def n_zero_roots(self) -> int: ...
    @property
    def omega(self) -> float: ...
    @property
    def rpm(self) -> float: ...
    @property
    def collective_deg(self) -> float: ...
    @property
    def coning_deg(self) -> float: ...
    @property
    def vectors(self) -> npt.NDArray[np.complex128]: ...
    @property
    def energy_fractions(self) -> npt.NDArray[np.float64]: ...
    @property
    def residual(self) -> float | None: ...
    @property
    def condition(self) -> float: ...
    @property
    def warnings(self) -> list[str]: ...
    def shape(
        self, s: _ArrayLike
    ) -> tuple[
        npt.NDArray[np.complex128], npt.NDArray[np.complex128], npt.NDArray[np.complex128]
    ]: ...
    def table(self, n_modes: int | None = None, all_modes: bool = False) -> str: ...
    @property
    def labels(self) -> list[str]: ...
    @property
    def converged(self) -> npt.NDArray[np.bool_]: ...
    @property
    def stable(self) -> npt.NDArray[np.bool_]: ...
    @property
    def is_stable(self) -> bool: ...
    @property
    def divergent_roots(self) -> npt.NDArray[np.float64]: ...
    @property
    def divergent_directions(self) -> list[str]: ...
    @property
    def blade_length(self) -> float: ...
    def plot_shapes(
        self, modes: Iterable[int | str] | None = None, stations: int = 60, fig: Any = None
    ) -> Any: ...
    def _repr_html_(self) -> str: ...
    def energy_by_part(self) -> EnergyByPart: ...
    def __len__(self) -> int: ...

@final
class Rotor:
    def __new__(cls, blade: Blade, retention: Retention | None = None) -> Rotor: ...
    def with_operating(
        self, rpm: float, collective_deg: float | None = None, coning_deg: float | None = None
    ) -> Rotor: ...
    @property
    def has_operating(self) -> bool: ...
    def batch(
        self,
        rpm: float | _ArrayLike,
        params: dict[str, _ArrayLike] | None = None,
        n_modes: int | None = None,
        vectors: bool = False,
        collective_deg: float | None = None,
        coning_deg: float | None = None,
        method: str = "lagrange",
        threads: int | None = None,
    ) -> dict[str, Any]: ...
    def batch_divergence(
        self,
        params: dict[str, _ArrayLike],
        collective_deg: float | None = None,
        coning_deg: float | None = None,
        threads: int | None = None,
    ) -> npt.NDArray[np.float64]: ...
    def modes(
        self,
        rpm: float,
        collective_deg: float | None = None,
        coning_deg: float | None = None,
        method: str = "lagrange",
        check: bool = False,
    ) -> Modes: ...
    def sensitivities(
        self,
        rpm: float,
        parameters: Sequence[str] | str,
        collective_deg: float | None = None,
        coning_deg: float | None = None,
        method: str = "lagrange",
    ) -> Sensitivities: ...
    def solve_for(
        self,
        parameter: str,
        mode: str = "lag 1",
        damping_ratio: float | None = None,
        frequency: float | None = None,
        per_rev: float | None = None,
        *,
        rpm: float,
        bounds: tuple[float, float],
        collective_deg: float | None = None,
        coning_deg: float | None = None,
        method: str = "lagrange",
    ) -> Solved: ...
    def hover(
        self,
        rpm: float,
        collective_deg: float,
        aerodynamics: Aerodynamics,
        precone_deg: float | None = None,
        steady_lag: bool = True,
    ) -> Hover: ...
    def hover_stability(
        self,
        rpm: float,
        collective_deg: _ArrayLike,
        aerodynamics: Aerodynamics,
        n_modes: int = 6,
        precone_deg: float | None = None,
    ) -> HoverSweep: ...
    def hover_campbell(
        self,
        rpm: _ArrayLike,
        collective_deg: float,
        aerodynamics: Aerodynamics,
        n_modes: int = 6,
        precone_deg: float | None = None,
    ) -> HoverSweep: ...
    def hover_sensitivities(
        self,
        rpm: float,
        collective_deg: float,
        aerodynamics: Aerodynamics,
        parameters: Sequence[str] | str,
        precone_deg: float | None = None,
    ) -> Sensitivities: ...
    def explore(
        self,
        hub: dict[str, float] | str | PathLike[str] | None = None,
        blades: int | None = None,
        **kw: Any,
    ) -> Any: ...
    def campbell(
        self,
        rpm: _ArrayLike,
        n_modes: int = 8,
        collective_deg: float | None = None,
        coning_deg: float | None = None,
        method: str = "lagrange",
        threads: int | None = None,
        operating_rpm: float | None = None,
    ) -> Campbell: ...
    def sweep(
        self,
        parameter: str,
        values: _ArrayLike,
        rpm: float | None = None,
        n_modes: int = 8,
        parameter2: str | None = None,
        values2: _ArrayLike | None = None,
        collective_deg: float | None = None,
        coning_deg: float | None = None,
        method: str = "lagrange",
    ) -> Sweep: ...
    def effective_delta3_ratio(
        self,
        rpm: float,
        collective_deg: float | None = None,
        coning_deg: float | None = None,
        method: str = "lagrange",
    ) -> float | None: ...
    def effective_alpha2_ratio(
        self,
        rpm: float,
        collective_deg: float | None = None,
        coning_deg: float | None = None,
        method: str = "lagrange",
    ) -> float | None: ...
    def restraint_ratios(self, rpm: float | None = None) -> dict[str, float]: ...
    def root_stiffness(self, rpm: float | None = None) -> npt.NDArray[np.float64]: ...
    def lag_sdof_ratio(
        self, rpm: float, include_snubber: bool = True, method: str = "lagrange"
    ) -> tuple[float, float]: ...
    def divergence_rpm(
        self, collective_deg: float | None = None, coning_deg: float | None = None
    ) -> float | None: ...
    def divergence(
        self, collective_deg: float | None = None, coning_deg: float | None = None
    ) -> dict[str, Any]: ...
    def rigid_divergence_rpm(self) -> float | None: ...
    def convergence(
        self,
        modes: Iterable[_Modes3],
        rpm: float,
        n_modes: int | None = None,
        collective_deg: float | None = None,
        coning_deg: float | None = None,
        method: str = "lagrange",
    ) -> npt.NDArray[np.float64]: ...
    def with_modes(self, modes: _Modes3) -> Rotor: ...
    def with_retention(self, retention: Retention) -> Rotor: ...
    def equivalent_hinges(
        self,
        rpm: float,
        collective_deg: float | None = None,
        coning_deg: float | None = None,
        method: str = "lagrange",
    ) -> dict[str, float]: ...
    @property
    def params(self) -> dict[str, float]: ...
    @property
    def param_units(self) -> dict[str, str]: ...
    def with_params(self, **params: float) -> Rotor: ...
    @staticmethod
    def from_bmodes(
        path: str | PathLike[str],
        modes: _Modes3 | None = None,
        basis: Any = None,
        ignore: Iterable[str] = (),
    ) -> Rotor: ...
    @staticmethod
    def from_toml(text: str) -> Rotor: ...
    def to_toml(self) -> str: ...
    @property
    def operating(self) -> dict[str, float]: ...
    @property
    def blade(self) -> Blade: ...
    @property
    def retention(self) -> Retention: ...
    @property
    def matrix_builds(self) -> int: ...

@final
class Campbell:
    @property
    def rpm(self) -> npt.NDArray[np.float64]: ...
    @property
    def frequency(self) -> npt.NDArray[np.float64]: ...
    @property
    def damping_ratio(self) -> npt.NDArray[np.float64]: ...
    @property
    def real_part(self) -> npt.NDArray[np.float64]: ...
    @property
    def kind(self) -> list[str]: ...
    @property
    def kind_at(self) -> list[list[str]]: ...
    @property
    def energy_fractions(self) -> npt.NDArray[np.float64]: ...
    @property
    def labels(self) -> list[str]: ...
    @property
    def reference(self) -> int: ...
    @property
    def operating_rpm(self) -> float | None: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def refinements(self) -> int: ...
    @property
    def _source(self) -> tuple[Rotor, float | None, float | None, str]: ...
    @property
    def omega(self) -> npt.NDArray[np.float64]: ...
    @property
    def reference_rpm(self) -> float: ...
    @property
    def frequency_hz(self) -> npt.NDArray[np.float64]: ...
    @property
    def per_rev(self) -> npt.NDArray[np.float64]: ...
    def placement(
        self,
        per_rev: Iterable[int] = (1, 2, 3, 4, 5, 6),
        rpm_band: tuple[float, float] | None = None,
        margin: float = 0.1,
        refine: bool = True,
    ) -> Placement: ...
    def to_pandas(self) -> Any: ...
    def rows(self) -> tuple[list[str], list[list[float]]]: ...
    def plot(
        self,
        ax: Any = None,
        per_rev: Iterable[int] = (1, 2, 3, 4, 5, 6),
        title: str | None = None,
        units: str | None = None,
        operating_rpm: float | None = None,
        damping: bool | str = False,
        placement: Placement | bool | None = None,
        blades: int | None = None,
        mark_veerings: bool = True,
    ) -> Any: ...
    def _mark_placement(self, ax: Any, placement: Placement, units: str, lines: Any) -> None: ...
    def _repr_html_(self) -> str: ...

@final
class Sweep:
    @property
    def parameter(self) -> str: ...
    @property
    def values(self) -> npt.NDArray[np.float64]: ...
    @property
    def frequency(self) -> npt.NDArray[np.float64]: ...
    @property
    def damping_ratio(self) -> npt.NDArray[np.float64]: ...
    @property
    def real_part(self) -> npt.NDArray[np.float64]: ...
    @property
    def kind(self) -> list[str]: ...
    @property
    def kind_at(self) -> list[list[str]]: ...
    @property
    def parameter2(self) -> str | None: ...
    @property
    def values2(self) -> npt.NDArray[np.float64] | None: ...
    @property
    def rpm_base(self) -> float: ...
    @property
    def energy_fractions(self) -> npt.NDArray[np.float64]: ...
    @property
    def labels(self) -> list[str]: ...
    @property
    def reference(self) -> int: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def refinements(self) -> int: ...
    def to_pandas(self) -> Any: ...
    def rows(self) -> tuple[list[str], list[list[float]]]: ...
    def plot(
        self,
        ax: Any = None,
        quantity: str = "frequency",
        damping: bool | None = None,
        log: bool | None = None,
    ) -> Any: ...
    def _repr_html_(self) -> str: ...

def paper_case(name: str, modes: _Modes3 | None = None, **overrides: float) -> Rotor: ...
def paper_tables() -> dict[str, dict[str, dict[str, float | tuple[float, ...]]]]: ...
def _placement(
    rpm: _ArrayLike,
    frequency: _ArrayLike,
    kind: list[str],
    per_rev: _ArrayLike,
    rpm_band: _ArrayLike | None = None,
    margin: float | None = None,
    rotor: Rotor | None = None,
    collective_deg: float | None = None,
    coning_deg: float | None = None,
    method: str = "lagrange",
) -> dict[str, Any]: ...

@final
class EnergyByPart:
    @property
    def parts(self) -> list[str]: ...
    @property
    def kind(self) -> list[str]: ...
    @property
    def frequency(self) -> npt.NDArray[np.float64]: ...
    @property
    def damping_ratio(self) -> npt.NDArray[np.float64]: ...
    @property
    def strain(self) -> npt.NDArray[np.float64]: ...
    @property
    def viscous(self) -> npt.NDArray[np.float64]: ...
    @property
    def structural(self) -> npt.NDArray[np.float64]: ...
    @property
    def dissipation(self) -> npt.NDArray[np.float64]: ...
    @property
    def predicted_damping_ratio(self) -> npt.NDArray[np.float64]: ...
    @property
    def has_dampers(self) -> bool: ...
    def share(self, mode: int | str, part: str) -> float: ...
    def table(self, n_modes: int | None = 6) -> str: ...
    def to_pandas(self) -> Any: ...
    def _repr_html_(self) -> str: ...

@final
class Sensitivities:
    @property
    def parameters(self) -> list[str]: ...
    @property
    def values(self) -> npt.NDArray[np.float64]: ...
    @property
    def kind(self) -> list[str]: ...
    @property
    def eigenvalues(self) -> npt.NDArray[np.complex128]: ...
    @property
    def d_eigenvalue(self) -> npt.NDArray[np.complex128]: ...
    @property
    def d_frequency(self) -> npt.NDArray[np.float64]: ...
    @property
    def d_damping_ratio(self) -> npt.NDArray[np.float64]: ...
    @property
    def valid(self) -> npt.NDArray[np.bool_]: ...
    @property
    def reasons(self) -> list[list[str | None]]: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def residual(self) -> float: ...
    @property
    def rpm(self) -> float: ...
    @property
    def collective_deg(self) -> float: ...
    @property
    def coning_deg(self) -> float: ...
    @property
    def normalized_frequency(self) -> npt.NDArray[np.float64]: ...
    @property
    def normalized_damping_ratio(self) -> npt.NDArray[np.float64]: ...
    @property
    def converged(self) -> npt.NDArray[np.bool_]: ...
    @property
    def _table(self) -> str: ...
    def normalized(self) -> Normalized: ...
    def table(self, n_modes: int | None = None, all_modes: bool = False) -> str: ...
    def to_pandas(self) -> Any: ...
    def _repr_html_(self) -> str: ...

@final
class Solved:
    def __new__(
        cls,
        parameter: str,
        value: float,
        mode: str,
        quantity: str,
        target: float,
        achieved: float,
        iterations: int,
        solves: int,
        bisections: int,
    ) -> Solved: ...
    @property
    def parameter(self) -> str: ...
    @property
    def value(self) -> float: ...
    @property
    def mode(self) -> str: ...
    @property
    def quantity(self) -> str: ...
    @property
    def target(self) -> float: ...
    @property
    def achieved(self) -> float: ...
    @property
    def iterations(self) -> int: ...
    @property
    def solves(self) -> int: ...
    @property
    def bisections(self) -> int: ...

@final
class LagDamping:
    def __new__(
        cls,
        parameter: str,
        value: float,
        angular_rate: float,
        worst_damping_ratio: float,
        worst_rpm: float,
        worst_label: str,
        margin: float,
        undamped_worst: float,
        evaluations: int,
        unit: str = "",
        element: str = "",
    ) -> LagDamping: ...
    @property
    def parameter(self) -> str: ...
    @property
    def value(self) -> float: ...
    @property
    def angular_rate(self) -> float: ...
    @property
    def worst_damping_ratio(self) -> float: ...
    @property
    def worst_rpm(self) -> float: ...
    @property
    def worst_label(self) -> str: ...
    @property
    def margin(self) -> float: ...
    @property
    def undamped_worst(self) -> float: ...
    @property
    def evaluations(self) -> int: ...
    @property
    def unit(self) -> str: ...
    @property
    def element(self) -> str: ...
    def __float__(self) -> float: ...

@final
class GroundResonanceModes:
    @property
    def rpm(self) -> float: ...
    @property
    def omega(self) -> float: ...
    @property
    def eigenvalues(self) -> npt.NDArray[np.complex128]: ...
    @property
    def frequency(self) -> npt.NDArray[np.float64]: ...
    @property
    def damping_ratio(self) -> npt.NDArray[np.float64]: ...
    @property
    def real_part(self) -> npt.NDArray[np.float64]: ...
    @property
    def stable(self) -> npt.NDArray[np.bool_]: ...
    @property
    def kind(self) -> list[str]: ...
    @property
    def labels(self) -> list[str]: ...
    @property
    def blade_mode(self) -> npt.NDArray[np.int64]: ...
    @property
    def harmonic(self) -> npt.NDArray[np.int64]: ...
    @property
    def tolerance(self) -> float: ...
    @property
    def blade(self) -> dict[str, Any]: ...
    @property
    def is_stable(self) -> bool: ...
    def table(self) -> str: ...
    def least_damped(self) -> tuple[str, float]: ...
    def __len__(self) -> int: ...

@final
class Coleman:
    @property
    def rpm(self) -> npt.NDArray[np.float64]: ...
    @property
    def frequency(self) -> npt.NDArray[np.float64]: ...
    @property
    def damping_ratio(self) -> npt.NDArray[np.float64]: ...
    @property
    def real_part(self) -> npt.NDArray[np.float64]: ...
    @property
    def kind(self) -> list[str]: ...
    @property
    def labels(self) -> list[str]: ...
    @property
    def labels_at(self) -> list[list[str]]: ...
    @property
    def blade_mode(self) -> npt.NDArray[np.int64]: ...
    @property
    def harmonic(self) -> npt.NDArray[np.int64]: ...
    @property
    def rotating(self) -> npt.NDArray[np.float64]: ...
    @property
    def blade_kind(self) -> list[str]: ...
    @property
    def hub_frequencies(self) -> tuple[float, float]: ...
    @property
    def bands(self) -> list[dict[str, Any]]: ...
    @property
    def reference(self) -> int: ...
    @property
    def blades(self) -> int: ...
    @property
    def left_out(self) -> npt.NDArray[np.float64]: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def represented(self) -> npt.NDArray[np.float64]: ...
    @property
    def omega(self) -> npt.NDArray[np.float64]: ...
    @property
    def unstable_bands(self) -> list[tuple[float, float]]: ...
    @property
    def stable(self) -> bool: ...
    def images(self) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def rows(self) -> tuple[list[str], list[list[float]]]: ...
    def plot(
        self,
        ax: Any = None,
        damping: bool = True,
        title: str | None = None,
        images: bool = True,
        hub_lines: bool = True,
        max_frequency: float | None = None,
    ) -> Any: ...

@final
class _GroundResonance:
    """N identical blades on a hub (docs/theory.md §7); wrapped by
    ``rotormodes.GroundResonance``. Results are dicts of arrays."""

    def __new__(
        cls,
        rotor: Rotor,
        blades: int,
        hub: dict[str, float],
        blade_modes: int | None = None,
        collective_deg: float | None = None,
        coning_deg: float | None = None,
        method: str = "lagrange",
    ) -> _GroundResonance: ...
    def modes(self, rpm: float) -> GroundResonanceModes: ...
    def blade_model(
        self, rpm: float, full: bool = False, count: int | None = None
    ) -> dict[str, Any]: ...
    def coleman(self, rpm: _ArrayLike) -> Coleman: ...
    def required_lag_damping(
        self,
        lo: float,
        hi: float,
        margin: float | None = None,
        parameter: str = "c_xi",
        n_rpm: int | None = None,
        unit_element: tuple[str, str] = ("", ""),
    ) -> LagDamping: ...
    @property
    def hub(self) -> dict[str, float]: ...
    @property
    def blades(self) -> int: ...
    @property
    def blade_modes(self) -> int: ...
    @property
    def hub_masses(self) -> tuple[float, float]: ...
    @property
    def hub_frequencies(self) -> tuple[float, float]: ...
    @property
    def operating(self) -> tuple[float, float]: ...
    @property
    def rotor(self) -> Rotor: ...
    @staticmethod
    def hub_from_toml(text: str) -> dict[str, float]: ...

@final
class Aerodynamics:
    """Quasi-steady strip-theory aerodynamics of a hovering rotor
    (docs/theory.md §9)."""

    def __new__(
        cls,
        blades: int | None = None,
        *,
        chord: float | _ArrayLike,
        lift_slope: float | None = None,
        drag_coefficient: float | None = None,
        air_density: float | None = None,
        root_cutout: float | None = None,
    ) -> Aerodynamics: ...
    @property
    def blades(self) -> int: ...
    @property
    def chord(self) -> float | npt.NDArray[np.float64]: ...
    @property
    def lift_slope(self) -> float: ...
    @property
    def drag_coefficient(self) -> float: ...
    @property
    def air_density(self) -> float: ...
    @property
    def root_cutout(self) -> float | None: ...
    def solidity(self, blade: Blade) -> float: ...
    def lock_number(self, blade: Blade) -> float: ...
    def with_params(self, **params: float) -> Aerodynamics: ...
    @staticmethod
    def from_toml(text: str) -> Aerodynamics | None: ...
    def to_toml(self) -> str: ...

@final
class Hover:
    """Hover modes about the steady hover state."""

    @property
    def frequency(self) -> npt.NDArray[np.float64]: ...
    @property
    def damping_ratio(self) -> npt.NDArray[np.float64]: ...
    @property
    def kind(self) -> list[str]: ...
    @property
    def eigenvalues(self) -> npt.NDArray[np.complex128]: ...
    @property
    def real_roots(self) -> npt.NDArray[np.float64]: ...
    @property
    def stable(self) -> list[bool]: ...
    @property
    def is_stable(self) -> bool: ...
    @property
    def equilibrium(self) -> dict[str, Any]: ...
    @property
    def modes(self) -> Modes: ...
    @property
    def rpm(self) -> float: ...
    @property
    def collective_deg(self) -> float: ...
    def table(self, n_modes: int | None = None) -> str: ...
    def __len__(self) -> int: ...

@final
class HoverSweep:
    """Hover modes over collective or rotor speed, followed by shape."""

    @property
    def swept(self) -> str: ...
    @property
    def collective_deg(self) -> npt.NDArray[np.float64]: ...
    @property
    def rpm(self) -> npt.NDArray[np.float64]: ...
    @property
    def frequency(self) -> npt.NDArray[np.float64]: ...
    @property
    def damping_ratio(self) -> npt.NDArray[np.float64]: ...
    @property
    def eigenvalues(self) -> npt.NDArray[np.complex128]: ...
    @property
    def kind(self) -> list[str]: ...
    @property
    def kind_at(self) -> list[list[str]]: ...
    @property
    def stable(self) -> npt.NDArray[np.bool_]: ...
    @property
    def equilibrium(self) -> dict[str, npt.NDArray[np.float64]]: ...
    @property
    def warnings(self) -> list[str]: ...
    def crossings(self, k: int) -> list[float]: ...
    def plot(
        self,
        modes: Sequence[int] | None = None,
        ax: Any = None,
        path: str | PathLike[str] | None = None,
        title: str | None = None,
    ) -> Any: ...
    def __len__(self) -> int: ...

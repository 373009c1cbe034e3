"""srpgnc: SRP-based orbit control at small bodies (Oguri & McMahon), from Python.

Every array is a float64 numpy array in SI units (m, m/s, m/s^2, rad, s) unless its name says
otherwise (``t_day``). Frames: N is the ecliptic J2000 inertial frame, ACH the
asteroid-centred Hill-like frame (x_ACH from the Sun to the body), ACAF the body-fixed frame of
a gravity field. Bad input raises ValueError with the message the ``srpgnc`` command line
prints (file, line, key and value).

High level:   run(scenario), campaign(file), data_dir()
Low level:    ShGravity, PolyhedronGravity, elements_from_cartesian, cartesian_from_elements,
              optical_srp_acceleration, frozen_terminator_orbit, solar_pressure, stark_confinement,
              energy_removal_per_orbit
Controller:   OrbitController(scenario).step(t, r_N, v_N)
"""
from __future__ import annotations

import json
import os
import pathlib
from typing import Any, Mapping, Union

import numpy as np

from . import _core

__version__: str = _core.__version__
__all__ = ["run", "RunResult", "campaign", "CampaignResult", "data_dir", "ShGravity", "PolyhedronGravity",
           "elements_from_cartesian", "cartesian_from_elements", "optical_srp_acceleration",
           "frozen_terminator_orbit", "solar_pressure", "stark_confinement",
           "energy_removal_per_orbit", "OrbitController", "NavigationFilter"]

Scenario = Union[str, os.PathLike, Mapping[str, Any]]


def data_dir() -> pathlib.Path:
    """The folder with the shipped ``scenarios/``, ``data/`` and ``tools/``.

    ``SRPGNC_DATA_DIR`` when set; else the source tree for a build-tree import, the package's
    ``share/`` for a pip install, ``<prefix>/share/srpgnc`` for a ``cmake --install``.
    """
    if os.environ.get("SRPGNC_DATA_DIR"):
        return pathlib.Path(os.environ["SRPGNC_DATA_DIR"])
    here = pathlib.Path(__file__).resolve().parent
    try:
        from . import _paths  # written by the build into the build tree only
        return pathlib.Path(_paths.data_dir)
    except ImportError:
        pass
    if (here / "share").is_dir():
        return here / "share"
    return here.parents[3] / "share" / "srpgnc"  # <prefix>/lib/python3/dist-packages/srpgnc


def _scenario_args(scenario: Scenario, base_dir: Union[str, os.PathLike, None]) -> tuple[str, bool, str]:
    """(path or text, is_text, base folder): a dict goes to the C++ reader as JSON (a YAML subset)."""
    if isinstance(scenario, Mapping):
        return json.dumps(scenario), True, str(pathlib.Path(base_dir or os.getcwd()).resolve())
    if isinstance(scenario, (str, os.PathLike)):
        return os.fspath(scenario), False, ""
    raise TypeError(f"scenario: a path or a dict with the YAML's keys, not {type(scenario).__name__}")


class RunResult:
    """The result of :func:`run`.

    Attributes:
        trajectory: dict of numpy arrays, one per trajectory.csv column (scenarios/README.md):
            ``t_s``, ``x_ACH_m`` ... ``raan_ref_rad`` (float64), ``elements_status`` and
            ``control_mode`` (str).
        summary: summary.json as a dict (docs/schema/summary.schema.json).
        events: the summary's events, a list of dicts (``type``, ``t_day``, ``detail``).
    """

    def __init__(self, columns: list[str], table: np.ndarray, text: list[list[str]], summary_json: str):
        numeric = len(columns) - len(text)
        self.trajectory: dict[str, np.ndarray] = {name: table[:, k] for k, name in enumerate(columns[:numeric])}
        for name, values in zip(columns[numeric:], text):
            self.trajectory[name] = np.array(values, dtype=object)
        self.summary: dict[str, Any] = json.loads(summary_json)
        self.events: list[dict[str, Any]] = self.summary["events"]

    @property
    def converged(self) -> bool:
        """The orbit-mean convergence verdict about the reference origin (summary['converged'])."""
        return bool(self.summary["converged"])

    def to_pandas(self):
        """The trajectory as a pandas DataFrame (needs pandas)."""
        import pandas as pd  # optional dependency
        return pd.DataFrame(self.trajectory)

    def __repr__(self) -> str:
        s = self.summary
        return (f"RunResult({s['scenario']!r}, {len(self.trajectory['t_s'])} samples, converged={s['converged']}, "
                f"events={[e['type'] for e in self.events]})")


def run(scenario: Scenario, base_dir: Union[str, os.PathLike, None] = None) -> RunResult:
    """Run a scenario: a YAML path, or a dict with the YAML's keys (relative file paths in a dict
    resolve against ``base_dir``, default the current folder). The GIL is released while it runs.
    """
    columns, table, status, summary = _core.run_scenario(*_scenario_args(scenario, base_dir))
    return RunResult(columns, table, status, summary)


class CampaignResult:
    """The result of :func:`campaign`: ``cases`` is a dict of arrays, one entry per case, named as
    the cases.csv columns of docs/campaigns.md: ``case``, the drawn values, ``outcome``,
    ``t_converged_day`` (NaN when not converged), ``final_da_m`` ... ``final_draan_rad``,
    ``r_min_m``, ``r_max_m``, ``alpha_at_limit_fraction``, ``time_in_shadow_day``, ``wall_s``, ``message``; ``summary`` is
    campaign.json as a dict."""

    def __init__(self, k, draw_names, draws, number_names, numbers, outcome, message, summary_json):
        self.cases: dict[str, np.ndarray] = {"case": np.asarray(k)}
        for j, name in enumerate(draw_names):
            self.cases[name] = draws[:, j]
        self.cases["outcome"] = np.array(outcome, dtype=object)
        for j, name in enumerate(number_names):  # the cases.csv columns after outcome, from the C++ table
            self.cases[name] = numbers[:, j]
        self.cases["message"] = np.array(message, dtype=object)
        self.summary: dict[str, Any] = json.loads(summary_json)

    def to_pandas(self):
        """The cases as a pandas DataFrame (needs pandas)."""
        import pandas as pd
        return pd.DataFrame(self.cases)


def campaign(file: Union[str, os.PathLike], cases: int | None = None, jobs: int | None = None) -> CampaignResult:
    """Run a Monte Carlo campaign file (docs/campaigns.md): the first ``cases`` cases (default all)
    on ``jobs`` threads (default one per core), without the GIL. Same draws and results as
    ``srpgnc campaign``."""
    if cases is not None and cases < 1:
        raise ValueError(f"cases: {cases} must be >= 1")
    jobs = jobs if jobs is not None else (os.cpu_count() or 1)
    if not 1 <= jobs <= 1024:
        raise ValueError(f"jobs: {jobs} must be in [1, 1024]")
    return CampaignResult(*_core.run_campaign(os.fspath(file), cases or 0, jobs))


class ShGravity:
    """Spherical-harmonic gravity from a coefficient file (docs/gravity_file_format.md), truncated
    to ``degree`` (<= 16), in the body-fixed frame ACAF. Vectorised over points, GIL released."""

    def __init__(self, path: Union[str, os.PathLike], degree: int):
        self._field = _core.ShGravity(os.fspath(path), degree)

    @classmethod
    def from_file(cls, path: Union[str, os.PathLike], degree: int) -> "ShGravity":
        return cls(path, degree)

    @property
    def degree(self) -> int:
        return self._field.degree

    @property
    def radius(self) -> float:
        """Reference radius R [m]; the series may diverge inside it (values are still returned)."""
        return self._field.radius

    @property
    def mu(self) -> float:
        """Gravitational parameter [m^3/s^2]."""
        return self._field.mu

    def acceleration(self, r) -> np.ndarray:
        """[m/s^2] acceleration at r [m], shape (N, 3) or (3,), ACAF; same shape out."""
        r = np.asarray(r, dtype=float)
        out = self._field.acceleration(r)
        return out.reshape(r.shape)

    def potential(self, r) -> np.ndarray:
        """[m^2/s^2] potential U (a = -grad U; U = -mu/r for a point mass) at r [m], (N, 3) -> (N,)."""
        r = np.asarray(r, dtype=float)
        out = self._field.potential(r)
        return out if r.ndim == 2 else out[0]


class PolyhedronGravity:
    """Constant-density polyhedron gravity (Werner & Scheeres 1997) of a shape model in km
    (OBJ, PDS .tab), centred on its centre of mass, scaled to ``mu``. Valid down to the surface."""

    def __init__(self, path: Union[str, os.PathLike], mu: float):
        self._model = _core.PolyhedronGravity(os.fspath(path), float(mu))

    @classmethod
    def from_file(cls, path: Union[str, os.PathLike], mu: float) -> "PolyhedronGravity":
        return cls(path, mu)

    @property
    def volume(self) -> float:
        """[m^3] volume of the mesh."""
        return self._model.volume

    def acceleration(self, r) -> np.ndarray:
        """[m/s^2] acceleration at r [m] (centre-of-mass frame of the mesh), (N, 3) -> (N, 3)."""
        r = np.asarray(r, dtype=float)
        return np.ascontiguousarray(self._model.evaluate(r)[:, 1:]).reshape(r.shape)

    def potential(self, r) -> np.ndarray:
        """[m^2/s^2] potential (a = -grad U, negative outside) at r [m], (N, 3) -> (N,)."""
        r = np.asarray(r, dtype=float)
        out = np.ascontiguousarray(self._model.evaluate(r)[:, 0])
        return out if r.ndim == 2 else out[0]


def elements_from_cartesian(states, mu: float) -> np.ndarray:
    """Osculating elements of states (N, 6) = (r [m], v [m/s]) about the origin: (N, 6) =
    (a [m], e, i, omega, raan, f [rad]). Circular and equatorial orbits get the conventional
    angles (omega = 0, raan = 0) of docs/conventions.md."""
    states = np.asarray(states, dtype=float)
    out = _core.elements_from_cartesian(states, float(mu))
    return out.reshape(states.shape)


def cartesian_from_elements(elements, mu: float) -> np.ndarray:
    """States (N, 6) = (r [m], v [m/s]) of elements (N, 6) = (a [m], e, i, omega, raan, f [rad])."""
    elements = np.asarray(elements, dtype=float)
    out = _core.cartesian_from_elements(elements, float(mu))
    return out.reshape(elements.shape)


def stark_confinement(states, mu: float, force: float) -> dict[str, np.ndarray]:
    """Confinement of states (N, 6) = (r [m], v [m/s]) in ACH axes in the Stark model: a point
    mass mu [m^3/s^2] and the Sun-facing SRP force [m/s^2] along +x_ACH (docs/capture.md).
    Returns ``margin`` [m^2/s^2] (E* - E: > 0 the energy the orbit may gain and stay confined,
    < 0 the energy it must lose; -inf where no energy confines it), ``confined`` (bool) and
    ``b1`` [m^3/s^2] (the separation constant of xi = r + x)."""
    states = np.asarray(states, dtype=float)
    out = _core.stark_confinement(states.reshape(-1, 6), float(mu), float(force))
    return {"margin": out[:, 0], "confined": out[:, 1] > 0.5, "b1": out[:, 2]}


def energy_removal_per_orbit(elements, mu: float, params: Mapping[str, float], alpha_max: float,
                             g0: float) -> np.ndarray:
    """[m^2/s^2] W (N,): the most Stark energy SRP inside the cone alpha <= alpha_max [rad] can
    remove in one orbit, for osculating elements (N, 6) about the centre in ACH axes (bound
    orbits), the optics ``params`` (as optical_srp_acceleration) and g0 [m/s^2]
    (docs/capture.md). With stark_confinement's margin: -margin/|W| orbits to confinement."""
    elements = np.asarray(elements, dtype=float)
    out = _core.energy_removal_per_orbit(elements.reshape(-1, 6), float(mu), dict(params), float(alpha_max), float(g0))
    return out.reshape(-1)


def true_anomaly_from_mean(mean_anomaly, e: float) -> np.ndarray:
    """[rad] true anomalies of mean anomalies [rad] (any shape) on an ellipse of eccentricity e in
    [0, 1): the library's Kepler solver (Danby's start, Halley steps)."""
    m = np.asarray(mean_anomaly, dtype=float)
    return _core.true_anomaly_from_mean(np.ascontiguousarray(m.ravel()), float(e)).reshape(m.shape)


def optical_srp_acceleration(alpha, beta, d, params: Mapping[str, float]) -> np.ndarray:
    """[m/s^2] SRP acceleration in ACH (paper Eq. 3) of a flat panel at pitch alpha in [0, pi/2]
    [rad], clock beta [rad] and Sun distance d [m] (arrays broadcast to one shape N -> (N, 3)).
    ``params``: sigma_m2_per_kg, rho, s, eps_front, eps_back and optionally lambertian."""
    alpha, beta, d = np.broadcast_arrays(np.asarray(alpha, float), np.asarray(beta, float), np.asarray(d, float))
    out = _core.optical_srp_acceleration(alpha.ravel(), beta.ravel(), d.ravel(), dict(params))
    return out.reshape(alpha.shape + (3,))


def solar_pressure(d: float) -> float:
    """[N/m^2] solar radiation pressure P(d) at Sun distance d [m] (paper Eq. 1)."""
    return _core.solar_pressure(float(d))


def frozen_terminator_orbit(scenario: Scenario, base_dir: Union[str, os.PathLike, None] = None) -> dict[str, float]:
    """The reference orbit a scenario designs (Eqs. 21-22, its ``reference:`` block): elements
    about the shifted origin (a_m, e, i_rad, omega_rad, raan_rad, f_rad), x_offset_m (along
    +x_ACH) and e_eq21 (Eq. 21's eccentricity)."""
    return _core.frozen_terminator_orbit(*_scenario_args(scenario, base_dir))


class OrbitController:
    """The flight controller of a scenario (its ``controller:``, ``reference:``, spacecraft and body
    blocks), for use inside a propagator of one's own.

    ``step(t, r_N, v_N, sun=None)`` takes the time t [s] since the scenario's epoch and the
    spacecraft's position [m] and inertial velocity [m/s] relative to the body in N, and
    optionally the body's heliocentric state from one's own ephemeris (a dict with ``r_AO_N_m``
    and ``v_AO_N_mps``, the body relative to the Sun in N; default: the scenario's body orbit at
    t), and returns a dict: the
    command (``alpha_rad``, ``beta_rad``, panel normal ``n_ACH``, ``quat_ACH_P_wxyz``), its SRP
    acceleration (``a_srp_ACH_mps2``, ``a_srp_N_mps2``), the diagnostics (``status``, ``mode``
    (``lyapunov`` or ``escape_guard``), ``energy_m2ps2`` (about the centre), ``chi_ACH``,
    ``V``, ``vdot_control``, ``g0_mps2``, ``elements``, ``elements_status``, ``element_errors``
    [m, -, rad, rad, rad]) and the state in ACH (``r_ACH_m``, ``v_ACH_mps``).
    """

    def __init__(self, scenario: Scenario, base_dir: Union[str, os.PathLike, None] = None):
        self._c = _core.OrbitController(*_scenario_args(scenario, base_dir))

    def step(self, t: float, r_N, v_N, sun: Mapping[str, Any] | None = None) -> dict[str, Any]:
        return self._c.step(float(t), np.asarray(r_N, dtype=float), np.asarray(v_N, dtype=float),
                            None if sun is None else dict(sun))

    def sun_state(self, t: float) -> dict[str, Any]:
        """The body's heliocentric state at t [s] (r_AO_N_m, v_AO_N_mps, d_m, f_rad, fdot_radps) and
        the rotation dcm_ACH_N (N components to ACH components)."""
        return self._c.sun_state(float(t))

    def initial_state(self) -> tuple[np.ndarray, np.ndarray]:
        """The scenario's initial (r_N [m], v_N [m/s]) relative to the body."""
        return self._c.initial_state()

    @property
    def mu(self) -> float:
        """The controller's gravitational parameter [m^3/s^2]."""
        return self._c.mu

    @property
    def reference(self) -> dict[str, float]:
        """Target elements about the shifted origin and its x_offset_m."""
        return self._c.reference


class NavigationFilter:
    """The onboard navigation filter of a scenario's ``navigation:`` block (docs/navigation.md),
    configured as ``srpgnc run`` configures it (knowledge model, landmark catalogue, the shape
    for the altimeter, the initial estimate drawn with the block's seed), for one's own
    measurements.

    ``step(t, alpha, beta, bearings=None, ranges=None, positions=None)`` propagates the estimate
    to t [s] with the panel attitude (alpha, beta) [rad] held since the last step and applies, in
    this order, the bearings (a dict: ``landmark`` indices (N,), measured unit vectors ``u_N``
    (N, 3), ``sigma_rad``), the altimeter ranges (``range_m`` (M,), ``sigma_m``) and the position
    fixes (``r_N`` (K, 3), ``sigma_m``); it returns the estimate: ``x`` (10,) = r_N [m], v_N
    [m/s], the SRP scale, the Gauss-Markov acceleration [m/s^2]; ``P`` (10, 10); ``status``;
    the counts ``accepted``, ``rejected``, ``singular``; ``nis`` and ``nis_dof``.

    ``predict_bearings(t, r_N, landmark)`` and ``predict_ranges(t, r_N)`` evaluate the measurement
    models at many positions (N, 3) at once: unit vectors with the residual axes and Jacobians
    (N, 2, 3), ranges (NaN where the ray misses) with their gradients (N, 3).
    """

    def __init__(self, scenario: Scenario, base_dir: Union[str, os.PathLike, None] = None):
        self._c = _core.NavigationFilter(*_scenario_args(scenario, base_dir))

    def step(self, t: float, alpha: float, beta: float, bearings: Mapping[str, Any] | None = None,
             ranges: Mapping[str, Any] | None = None, positions: Mapping[str, Any] | None = None) -> dict[str, Any]:
        """Propagate to t [s] (at or after the last step, at most 30 days after it) with the panel
        attitude (alpha, beta) [rad] held, and apply the measurements: ``bearings`` {landmark (N,)
        integer indices into landmarks_B, u_N (N, 3) unit vectors, sigma_rad > 0}, ``ranges``
        {range_m (M,), sigma_m > 0}, ``positions`` {r_N (K, 3) [m], sigma_m > 0}. ValueError
        names any argument outside that; Ctrl-C raises KeyboardInterrupt after the step."""
        return self._c.step(float(t), float(alpha), float(beta), None if bearings is None else dict(bearings),
                            None if ranges is None else dict(ranges), None if positions is None else dict(positions))

    def estimate(self) -> dict[str, Any]:
        """The estimate of the last step (or the initial one)."""
        return self._c.estimate()

    def predict_bearings(self, t: float, r_N, landmark: int) -> dict[str, np.ndarray]:
        return self._c.predict_bearings(float(t), np.asarray(r_N, dtype=float), int(landmark))

    def predict_ranges(self, t: float, r_N) -> dict[str, np.ndarray]:
        return self._c.predict_ranges(float(t), np.asarray(r_N, dtype=float))

    @property
    def landmarks_B(self) -> np.ndarray:
        """The catalogue's landmarks (N, 3) [m], body-fixed axes about the centre."""
        return self._c.landmarks_B

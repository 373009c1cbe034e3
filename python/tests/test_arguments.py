"""Every entry point checks its arguments with the YAML reader's bounds (io/bounds.hpp) and
raises ValueError naming the argument: no inf, NaN or silent default comes back. Oracle: the
bounds themselves (a value just outside is refused, one inside accepted) and Python's own signal
machinery for Ctrl-C."""
import signal

import numpy as np
import pytest

import srpgnc
from conftest import FIELD, S2, SHAPE

PARAMS = dict(sigma_m2_per_kg=1 / 74, rho=0.5, s=2 / 3, eps_front=0.5, eps_back=0.5)
AU = 1.495978707e11


@pytest.mark.parametrize("d", [-1.0, 0.0, 1e-300, float("nan"), float("inf"), 1e300])
def test_sun_distance_outside_the_bounds_is_a_value_error(d):
    with pytest.raises(ValueError, match="^d"):
        srpgnc.solar_pressure(d)
    with pytest.raises(ValueError, match="d"):
        srpgnc.optical_srp_acceleration(0.1, 0.0, d, PARAMS)
    assert np.isfinite(srpgnc.solar_pressure(AU))


@pytest.mark.parametrize("mu", [0.0, -4.0, 1e-300, float("nan"), 1e20])
def test_mu_outside_the_bounds_is_a_value_error(mu):
    state = np.array([2000.0, 0.0, 0.0, 0.0, 0.045, 0.0])
    with pytest.raises(ValueError, match="^mu"):
        srpgnc.elements_from_cartesian(state, mu)
    with pytest.raises(ValueError, match="^mu"):
        srpgnc.cartesian_from_elements(np.array([2000.0, 0.1, 1.0, 0.0, 0.0, 0.0]), mu)
    with pytest.raises(ValueError, match="^mu"):
        srpgnc.PolyhedronGravity.from_file(SHAPE, mu)


def test_a_string_or_out_of_range_parameter_is_a_value_error_naming_it():
    with pytest.raises(ValueError, match=r"params\['rho'\].*not a number"):
        srpgnc.optical_srp_acceleration(0.1, 0.0, AU, dict(PARAMS, rho="half"))
    with pytest.raises(ValueError, match=r"params\['sigma_m2_per_kg'\]"):
        srpgnc.optical_srp_acceleration(0.1, 0.0, AU, dict(PARAMS, sigma_m2_per_kg=1e-300))
    for degree in (-1, 17):
        with pytest.raises(ValueError, match="^degree"):
            srpgnc.ShGravity.from_file(FIELD, degree)
    assert srpgnc.ShGravity.from_file(FIELD, 0).degree == 0


def test_a_non_finite_time_is_a_value_error():
    controller = srpgnc.OrbitController(S2)
    with pytest.raises(ValueError, match="^t"):
        controller.sun_state(float("nan"))
    with pytest.raises(ValueError, match="^t"):
        r, v = controller.initial_state()
        controller.step(float("inf"), r, v)


def test_bad_input_files_are_value_errors(tmp_path):
    with pytest.raises(ValueError, match="is a character device"):
        srpgnc.ShGravity.from_file("/dev/zero", 4)
    with pytest.raises(ValueError, match="is a character device"):
        srpgnc.PolyhedronGravity.from_file("/dev/zero", 4.0)
    with pytest.raises(ValueError, match="is a directory"):
        srpgnc.run(str(tmp_path))


class Stop(Exception):
    pass


def test_a_signal_stops_a_run_at_the_next_control_tick():
    """A repeating 10 ms timer whose handler raises on its third call. The handler can only run
    while run() is in C++ if run() asks Python for pending signals (signals arriving during a
    C++ call coalesce into one call after it): so Stop is raised from inside run() only when the
    run checks at its control ticks. A 100-day S2 lasts far longer than 30 ms on any machine."""
    calls = []

    def handler(signum, frame):
        calls.append(signum)
        if len(calls) == 3:
            raise Stop()

    previous = signal.signal(signal.SIGALRM, handler)
    signal.setitimer(signal.ITIMER_REAL, 0.01, 0.01)
    try:
        with pytest.raises(Stop):
            srpgnc.run(dict(_s2_dict(), duration_day=100))
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0, 0)
        signal.signal(signal.SIGALRM, previous)
    assert len(calls) >= 3


def _s2_dict():
    import yaml

    doc = yaml.safe_load(open(S2, encoding="utf-8"))
    base = S2.parent
    doc["body"] = str((base / doc["body"]).resolve())
    doc["gravity"]["file"] = str((base / doc["gravity"]["file"]).resolve())
    return doc

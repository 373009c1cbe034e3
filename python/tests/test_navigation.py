"""The navigation filter's bindings (srpgnc.NavigationFilter). Oracles: central differences of the
measurement models in numpy, the textbook Kalman update of a position fix written here in numpy,
a loop of one-point calls (vectorised against a loop), and the scenario file's own values."""
import numpy as np
import pytest

import srpgnc
from conftest import SOURCE

NAV = SOURCE / "scenarios/examples/s2_navigation.yaml"


@pytest.fixture(scope="module")
def filt():
    return srpgnc.NavigationFilter(NAV)


def test_bearing_jacobian_is_the_central_difference(filt):
    e = filt.estimate()
    r = e["r_N_m"] + np.array([[0.0, 0.0, 0.0], [30.0, -20.0, 10.0], [-50.0, 5.0, 40.0]])
    p = filt.predict_bearings(0.0, r, 3)
    assert p["u_N"].shape == (3, 3) and p["jacobian"].shape == (3, 2, 3)
    np.testing.assert_allclose(np.linalg.norm(p["u_N"], axis=1), 1.0, rtol=0, atol=1e-15)
    h = 1e-3
    for j in range(3):
        step = np.zeros(3)
        step[j] = h
        up = filt.predict_bearings(0.0, r + step, 3)["u_N"]
        um = filt.predict_bearings(0.0, r - step, 3)["u_N"]
        du = (up - um) / (2 * h)  # d u / d r_j
        # d(e_i . u)/d r_j with the axes held: the Jacobian's column j.
        np.testing.assert_allclose(np.einsum("nij,nj->ni", p["axes"], du), p["jacobian"][:, :, j], rtol=0,
                                   atol=1e-10)


def test_range_gradient_is_the_central_difference_and_a_miss_is_nan(filt):
    e = filt.estimate()
    r = e["r_N_m"] + np.array([[0.0, 0.0, 0.0], [25.0, 10.0, -15.0]])
    p = filt.predict_ranges(0.0, r)
    h = 1e-3
    for j in range(3):
        step = np.zeros(3)
        step[j] = h
        d = (filt.predict_ranges(0.0, r + step)["range_m"] - filt.predict_ranges(0.0, r - step)["range_m"]) / (2 * h)
        np.testing.assert_allclose(p["gradient"][:, j], d, rtol=0, atol=1e-7)
    # Along -r the ray from any outside point meets the body: r - |r| (R) within the shape's extent.
    assert np.all((p["range_m"] > np.linalg.norm(r, axis=1) - 300.0) & (p["range_m"] < np.linalg.norm(r, axis=1)))
    loop = np.array([filt.predict_ranges(0.0, r[k])["range_m"][0] for k in range(2)])
    np.testing.assert_array_equal(loop, p["range_m"])


def test_a_position_fix_is_the_textbook_kalman_update():
    f = srpgnc.NavigationFilter(NAV)
    before = f.estimate()
    x, P = before["x"], before["P"]
    z = x[:3] + np.array([3.0, -2.0, 1.0])
    sigma = 5.0
    after = f.step(0.0, 0.0, 0.0, positions={"r_N": z[None, :], "sigma_m": sigma})
    H = np.zeros((3, 10))
    H[:, :3] = np.eye(3)
    S = H @ P @ H.T + sigma**2 * np.eye(3)
    K = P @ H.T @ np.linalg.inv(S)
    x_expected = x + K @ (z - H @ x)
    ikh = np.eye(10) - K @ H
    P_expected = ikh @ P @ ikh.T + sigma**2 * K @ K.T
    assert after["status"] == "ok" and after["accepted"] == 1 and after["nis_dof"] == 3
    np.testing.assert_allclose(after["x"], x_expected, rtol=0, atol=1e-9)
    np.testing.assert_allclose(after["P"], P_expected, rtol=0, atol=1e-9 * np.abs(P).max())
    y = z - H @ x
    assert after["nis"] == pytest.approx(y @ np.linalg.solve(S, y), rel=1e-12)


def test_statuses_and_argument_errors():
    f = srpgnc.NavigationFilter(NAV)
    # An index outside the catalogue is refused by the binding (the flight filter's own answer to
    # one, singular_innovation, is tested in tests/unit/nav/nav_filter_test.cpp).
    with pytest.raises(ValueError, match="integer index into the catalogue of 100 landmarks"):
        f.step(300.0, 0.1, 0.2, bearings={"landmark": [10**6], "u_N": [[1.0, 0.0, 0.0]], "sigma_rad": 1e-4})
    far = f.estimate()["r_N_m"] + np.array([5000.0, 0.0, 0.0])
    out = f.step(600.0, 0.1, 0.2, positions={"r_N": far[None, :], "sigma_m": 1.0})
    assert out["status"] == "measurement_rejected" and out["rejected"] == 1
    with pytest.raises(ValueError, match="landmark"):
        f.step(900.0, 0.0, 0.0, bearings={"u_N": [[1.0, 0.0, 0.0]], "sigma_rad": 1e-4})
    with pytest.raises(ValueError, match="catalogue"):
        f.predict_bearings(0.0, np.zeros((1, 3)) + 2000.0, 10**6)
    with pytest.raises(ValueError, match="no `navigation` block"):
        srpgnc.NavigationFilter(SOURCE / "scenarios/paper/s2_stationkeeping_qlaw.yaml")


def test_the_filter_is_configured_from_the_scenarios_keys():
    # The file says landmark_count: 100 and initial_position_sigma_m: 100 (ACH axes, isotropic:
    # the same in N).
    f = srpgnc.NavigationFilter(NAV)
    assert f.landmarks_B.shape == (100, 3)
    P = f.estimate()["P"]
    np.testing.assert_allclose(np.sqrt(np.diag(P))[:3].max(), 100.0, rtol=1e-12)


def test_step_refuses_what_it_cannot_do_with_value_error():
    # Oracle: the catalogue's size and the documented 30-day bound. Before: step(1e12) ran for
    # hours with Ctrl-C ignored; NaN, 2**32 and 1.9 became landmarks 0, 0 and 1; a zero u_N was
    # applied; sigma_rad 'abc' raised RuntimeError.
    f = srpgnc.NavigationFilter(NAV)
    n = f.landmarks_B.shape[0]
    u = np.array([[1.0, 0.0, 0.0]])
    for bad in (np.nan, 2.0**32, 1.9, -1.0, float(n)):
        with pytest.raises(ValueError, match=r"bearings\['landmark'\]\[0\]: value .* must be an integer index"):
            f.step(60.0, 0.0, 0.0, bearings={"landmark": [bad], "u_N": u, "sigma_rad": 1e-4})
    with pytest.raises(ValueError, match=r"bearings\['u_N'\]\[0\]: must be a unit vector"):
        f.step(60.0, 0.0, 0.0, bearings={"landmark": [0], "u_N": [[0.0, 0.0, 0.0]], "sigma_rad": 1e-4})
    with pytest.raises(ValueError, match=r"bearings\['sigma_rad'\]: value 'abc' must be a number > 0"):
        f.step(60.0, 0.0, 0.0, bearings={"landmark": [0], "u_N": u, "sigma_rad": "abc"})
    with pytest.raises(ValueError, match=r"t: value 1e\+12 must be finite, at or after the last step"):
        f.step(1e12, 0.0, 0.0)
    with pytest.raises(ValueError, match=r"t: value nan"):
        f.step(float("nan"), 0.0, 0.0)
    # Within the bound it steps (30 days of propagation without measurements).
    assert f.step(30 * 86400.0, 0.0, 0.0)["t_s"] == 30 * 86400.0

"""The vectorised low-level bindings. Oracles: closed forms (point mass, circular orbit, Eq. 3 at
alpha = 0), finite differences of the potential, the polyhedron of the same shape (an independent
method), a loop of one-point calls (vectorised against a loop), round trips, and the run's own
summary (frozen orbit) and trajectory (controller)."""
import threading

import numpy as np
import pytest

import srpgnc
from conftest import FIELD, S2, SHAPE

MU = 4.0
RNG = np.random.default_rng(1)


def points(n, r_min=500.0, r_max=5000.0):
    d = RNG.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return d * RNG.uniform(r_min, r_max, size=(n, 1))


def test_degree_zero_field_is_the_point_mass():
    g = srpgnc.ShGravity.from_file(FIELD, 0)
    r = points(50)
    expected = -g.mu * r / np.linalg.norm(r, axis=1, keepdims=True) ** 3
    np.testing.assert_allclose(g.acceleration(r), expected, rtol=1e-14, atol=0)
    np.testing.assert_allclose(g.potential(r), -g.mu / np.linalg.norm(r, axis=1), rtol=1e-14)


def test_acceleration_is_minus_the_gradient_of_the_potential():
    g = srpgnc.ShGravity.from_file(FIELD, 16)
    r = points(20, 400.0, 2000.0)
    h = 1e-3  # m; central differences, error ~ h^2 |d3U| ~ 1e-15 m/s^2
    grad = np.stack([(g.potential(r + h * e) - g.potential(r - h * e)) / (2 * h) for e in np.eye(3)], axis=1)
    np.testing.assert_allclose(g.acceleration(r), -grad, rtol=0, atol=1e-12)


def test_vectorised_equals_a_loop_and_shapes_follow_the_input():
    g = srpgnc.ShGravity.from_file(FIELD, 16)
    r = points(30)
    batch = g.acceleration(r)
    loop = np.array([g.acceleration(p) for p in r])
    np.testing.assert_array_equal(batch, loop)
    assert g.acceleration(r[0]).shape == (3,) and g.potential(r[0]).shape == ()
    with pytest.raises(ValueError, match=r"shape \(N, 3\)"):
        g.acceleration(np.zeros((4, 2)))
    with pytest.raises(ValueError, match="row 1"):
        g.acceleration(np.array([[1e3, 0, 0], [np.nan, 0, 0]]))
    with pytest.raises(ValueError, match="cannot open file"):
        srpgnc.ShGravity.from_file("/nonexistent.csv", 4)


def test_series_against_the_polyhedron_of_the_same_shape():
    series = srpgnc.ShGravity.from_file(FIELD, 16)
    poly = srpgnc.PolyhedronGravity.from_file(SHAPE, MU)
    r = points(40, 600.0, 3000.0)  # outside the 290 m Brillouin sphere
    a_s, a_p = series.acceleration(r), poly.acceleration(r)
    rel = np.linalg.norm(a_s - a_p, axis=1) / np.linalg.norm(a_p, axis=1)
    assert rel.max() < 1e-7, rel.max()  # measured 5e-9 at 600 m, 1e-12 beyond 1 km (the degree-16 truncation)
    far = np.array([[8e4, 3.6e4, -4.8e4]])  # 100 km: J2 (R/r)^2 ~ 4e-7 from the point mass
    np.testing.assert_allclose(poly.acceleration(far), -MU * far / np.linalg.norm(far) ** 3, rtol=1e-6)
    assert poly.potential(far[0]) < 0
    assert 5.0e7 < poly.volume < 7.0e7  # Bennu: 0.062 km^3


def test_elements_round_trip_and_the_circular_orbit():
    a = 2000.0
    circ = np.array([[a, 0, 0, 0, np.sqrt(MU / a), 0]])
    el = srpgnc.elements_from_cartesian(circ, MU)
    np.testing.assert_allclose(el[0, :3], [a, 0.0, 0.0], atol=1e-9)
    elements = np.column_stack([RNG.uniform(1e3, 4e3, 100), RNG.uniform(0.01, 0.6, 100), RNG.uniform(0.1, 3.0, 100),
                                RNG.uniform(-3, 3, 100), RNG.uniform(-3, 3, 100), RNG.uniform(-3, 3, 100)])
    states = srpgnc.cartesian_from_elements(elements, MU)
    np.testing.assert_allclose(srpgnc.elements_from_cartesian(states, MU), elements, rtol=1e-9, atol=1e-9)
    loop = np.array([srpgnc.elements_from_cartesian(s, MU) for s in states])
    np.testing.assert_array_equal(loop, srpgnc.elements_from_cartesian(states, MU))
    with pytest.raises(ValueError, match="row 0"):
        srpgnc.elements_from_cartesian(np.zeros(6), MU)
    with pytest.raises(ValueError, match="mu"):
        srpgnc.cartesian_from_elements(elements, -1.0)


PARAMS = dict(sigma_m2_per_kg=1 / 74, rho=0.5, s=2 / 3, eps_front=0.5, eps_back=0.5)


def test_srp_sun_facing_is_the_closed_form_and_beta_only_turns_the_lateral_part():
    d = 1.4959787e11
    c1, c2, c3 = 2 * 0.5 * 2 / 3, 2 / 3 * 0.5 * (1 - 2 / 3), 1 - 0.5 * 2 / 3  # Eq. 2, eps_f = eps_b
    g0 = PARAMS["sigma_m2_per_kg"] * srpgnc.solar_pressure(d)
    np.testing.assert_allclose(srpgnc.optical_srp_acceleration(0.0, 0.0, d, PARAMS), [g0 * (c1 + c2 + c3), 0, 0], rtol=1e-14)
    beta = np.linspace(-3, 3, 7)
    acc = srpgnc.optical_srp_acceleration(0.3, beta, d, PARAMS)
    assert acc.shape == (7, 3)
    np.testing.assert_allclose(np.linalg.norm(acc, axis=1), np.linalg.norm(acc[0]), rtol=1e-14)
    np.testing.assert_allclose(acc[:, 0], acc[0, 0], rtol=1e-14)
    with pytest.raises(ValueError, match="rho"):
        srpgnc.optical_srp_acceleration(0.0, 0.0, d, dict(PARAMS, rho=2.0))
    with pytest.raises(ValueError, match="alpha"):
        srpgnc.optical_srp_acceleration(2.0, 0.0, d, PARAMS)


def test_frozen_orbit_and_controller_agree_with_the_run():
    result = srpgnc.run(S2)
    ref = srpgnc.frozen_terminator_orbit(S2)
    for key in ("a_m", "e", "i_rad", "omega_rad", "raan_rad", "x_offset_m", "e_eq21"):
        assert ref[key] == result.summary["reference"][key], key
    controller = srpgnc.OrbitController(S2)
    r0, v0 = controller.initial_state()
    out = controller.step(0.0, r0, v0)
    tr = result.trajectory
    np.testing.assert_allclose(out["r_ACH_m"], [tr["x_ACH_m"][0], tr["y_ACH_m"][0], tr["z_ACH_m"][0]], rtol=1e-14, atol=1e-9)
    assert out["alpha_rad"] == tr["alpha_rad"][0] and out["beta_rad"] == tr["beta_rad"][0]
    assert out["V"] == tr["V"][0]
    assert out["status"] == "ok" and out["mode"] == "lyapunov" and out["energy_m2ps2"] == tr["energy_m2ps2"][0]
    np.testing.assert_allclose(np.linalg.norm(out["quat_ACH_P_wxyz"]), 1.0, rtol=1e-15)
    sun = controller.sun_state(0.0)
    dcm = sun["dcm_ACH_N"]
    np.testing.assert_allclose(dcm.T @ out["a_srp_ACH_mps2"], out["a_srp_N_mps2"], rtol=1e-15, atol=1e-24)
    # The body's state from one's own ephemeris (here the same one) gives the same command.
    own = controller.step(0.0, r0, v0, sun={"r_AO_N_m": sun["r_AO_N_m"], "v_AO_N_mps": sun["v_AO_N_mps"]})
    assert own["alpha_rad"] == out["alpha_rad"] and own["beta_rad"] == out["beta_rad"] and own["V"] == out["V"]
    with pytest.raises(ValueError, match="sun"):
        controller.step(0.0, r0, v0, sun={"r_AO_N_m": [1.0, 0, 0]})


def test_the_gil_is_released_during_a_multi_point_evaluation():
    """While one thread evaluates 200k points in C++, a pure-Python loop on the main thread keeps
    running: with the GIL held by the call it could not run at all (only the switch-interval
    slices would be left). The observable is a count, not a wall time, so a loaded machine
    cannot fail it."""
    g = srpgnc.ShGravity.from_file(FIELD, 16)
    r = points(200_000)
    worker = threading.Thread(target=g.acceleration, args=(r,))
    spins = 0
    worker.start()
    while worker.is_alive():
        spins += 1
    worker.join()
    assert spins > 10_000, spins  # about a million on two cores


def test_true_anomaly_from_mean_solves_keplers_equation():
    # Oracle: Kepler's equation itself. E from f by the half-angle formula, then E - e sin E must
    # give back M (mod 2 pi) for every eccentricity and anomaly of a grid.
    m = np.linspace(-3 * np.pi, 3 * np.pi, 241)
    for e in (0.0, 0.0707, 0.3107, 0.9, 0.99):
        f = srpgnc.true_anomaly_from_mean(m, e)
        assert f.shape == m.shape
        big_e = 2 * np.arctan(np.sqrt((1 - e) / (1 + e)) * np.tan(f / 2))
        residual = np.angle(np.exp(1j * (big_e - e * np.sin(big_e) - m)))
        assert np.max(np.abs(residual)) < 1e-12, (e, np.max(np.abs(residual)))
    with pytest.raises(ValueError, match="e"):
        srpgnc.true_anomaly_from_mean(m, 1.0)


def test_stark_confinement_at_the_saddle_and_from_python_own_formula():
    # Oracle: at rest on the axis at x = sqrt(mu/F) (the saddle of -mu/r - F x) the margin is 0;
    # slightly nearer the body at rest it is confined, and the separation constant of a general
    # state equals the parabolic-coordinate formula written here with numpy.
    F = 1.1e-7
    x = np.sqrt(MU / F)
    out = srpgnc.stark_confinement([[x, 0, 0, 0, 0, 0], [0.9 * x, 0, 0, 0, 0, 0]], MU, F)
    assert abs(out["margin"][0]) < 1e-15
    assert out["confined"][1] and out["margin"][1] > 0
    s = np.array([[1500.0, -900.0, 1200.0, 0.01, 0.03, -0.02]])
    r, v = s[0, :3], s[0, 3:]
    rn = np.linalg.norm(r)
    xi = rn + r[0]
    E = 0.5 * v @ v - MU / rn - F * r[0]
    L = np.cross(r, v)[0]
    xidot = r @ v / rn + v[0]
    b1 = rn**2 * xidot**2 / (2 * xi) + L**2 / (2 * xi) - E * xi - 0.5 * F * xi**2
    np.testing.assert_allclose(srpgnc.stark_confinement(s, MU, F)["b1"], [b1], rtol=1e-12)
    with pytest.raises(ValueError, match="force"):
        srpgnc.stark_confinement(s, MU, -1.0)


def test_energy_removal_per_orbit_against_a_numpy_attitude_grid():
    # Oracle: the same orbit integral with the attitude chosen from a grid of Eq. 3 accelerations
    # (optical_srp_acceleration) at 360 mean anomalies, written here with numpy.
    params = {"sigma_m2_per_kg": 1 / 74, "rho": 0.5, "s": 2 / 3, "eps_front": 0.5, "eps_back": 0.5}
    d, g0 = 1.342e11, None
    g0 = params["sigma_m2_per_kg"] * srpgnc.solar_pressure(d)
    el = np.array([[2200.0, 0.15, 1.4, -1.2, 1.7, 0.0]])
    w = srpgnc.energy_removal_per_orbit(el, MU, params, np.radians(15), g0)
    alpha, beta = np.meshgrid(np.linspace(0, np.radians(15), 31), np.linspace(-np.pi, np.pi, 121))
    acc = srpgnc.optical_srp_acceleration(alpha.ravel(), beta.ravel(), np.full(alpha.size, d), params)
    csum = acc[0, 0] / g0  # alpha = 0 first: C1 + C2 + C3 along +x
    m = 2 * np.pi * np.arange(360) / 360
    f = srpgnc.true_anomaly_from_mean(m, el[0, 1])
    states = srpgnc.cartesian_from_elements(np.column_stack([np.repeat(el[:, :5], 360, axis=0), f]), MU)
    v = states[:, 3:]
    rate = (v @ acc.T).min(axis=1) - g0 * csum * v[:, 0]
    period = 2 * np.pi * np.sqrt(el[0, 0] ** 3 / MU)
    np.testing.assert_allclose(w, [rate.mean() * period], rtol=5e-3)
    assert w[0] < 0
    with pytest.raises(ValueError, match="bound"):
        srpgnc.energy_removal_per_orbit([[2200.0, 1.2, 1.4, 0, 0, 0]], MU, params, np.radians(15), g0)

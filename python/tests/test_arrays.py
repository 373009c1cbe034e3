"""Every array the module returns, under whichever numpy runs the suite (Debian's 1.24, or numpy 2
in the ctest leg python.numpy2): its strides are those of a C-contiguous array of its dtype, and
its values equal a loop of one-point calls or an independent closed form (vector norms, an
orthonormal matrix, consecutive case numbers). Oracle of the strides: numpy's own itemsize."""
import numpy as np

import srpgnc
from conftest import FIELD, S2, SHAPE, SOURCE

RNG = np.random.default_rng(7)


def contiguous(a, shape):
    """a has the shape given and C-contiguous strides computed from numpy's itemsize."""
    a = np.asarray(a)
    assert a.shape == shape, (a.shape, shape)
    expected = []
    step = a.itemsize
    for n in reversed(shape):
        expected.insert(0, step)
        step *= n
    assert a.strides == tuple(expected), (a.strides, tuple(expected))
    return a


def points(n):
    d = RNG.normal(size=(n, 3))
    return d / np.linalg.norm(d, axis=1, keepdims=True) * RNG.uniform(600.0, 4000.0, size=(n, 1))


def test_gravity_arrays_against_one_point_calls():
    r = points(7)
    series = srpgnc.ShGravity.from_file(FIELD, 8)
    poly = srpgnc.PolyhedronGravity.from_file(SHAPE, 4.0)
    for field in (series, poly):
        a = contiguous(field.acceleration(r), (7, 3))
        u = contiguous(field.potential(r), (7,))
        for k in range(7):
            np.testing.assert_array_equal(a[k], field.acceleration(r[k]))
            assert u[k] == field.potential(r[k])
        assert len(set(u.tolist())) == 7  # distinct points, distinct potentials


def test_element_and_srp_arrays_against_one_point_calls():
    mu = 4.0
    el = np.column_stack([RNG.uniform(1e3, 4e3, 5), RNG.uniform(0.01, 0.5, 5), RNG.uniform(0.1, 3.0, 5),
                          RNG.uniform(-3, 3, 5), RNG.uniform(-3, 3, 5), RNG.uniform(-3, 3, 5)])
    states = contiguous(srpgnc.cartesian_from_elements(el, mu), (5, 6))
    back = contiguous(srpgnc.elements_from_cartesian(states, mu), (5, 6))
    for k in range(5):
        np.testing.assert_array_equal(states[k], srpgnc.cartesian_from_elements(el[k], mu))
        np.testing.assert_array_equal(back[k], srpgnc.elements_from_cartesian(states[k], mu))
    params = dict(sigma_m2_per_kg=1 / 74, rho=0.5, s=2 / 3, eps_front=0.5, eps_back=0.5)
    beta = np.linspace(-2.0, 2.0, 4)
    acc = contiguous(srpgnc.optical_srp_acceleration(0.2, beta, 1.5e11, params), (4, 3))
    for k in range(4):
        np.testing.assert_array_equal(acc[k], srpgnc.optical_srp_acceleration(0.2, beta[k], 1.5e11, params))


def test_controller_vectors_against_closed_forms():
    c = srpgnc.OrbitController(S2)
    r0, v0 = c.initial_state()
    contiguous(r0, (3,))
    contiguous(v0, (3,))
    assert len(set(r0.tolist())) == 3 and np.linalg.norm(r0) > 1000.0  # a 2 km orbit, three distinct components
    out = c.step(0.0, r0, v0)
    for key in ("n_ACH", "chi_ACH", "r_ACH_m", "v_ACH_mps", "a_srp_ACH_mps2", "a_srp_N_mps2"):
        contiguous(out[key], (3,))
    contiguous(out["quat_ACH_P_wxyz"], (4,))
    contiguous(out["element_errors"], (5,))
    sun = c.sun_state(0.0)
    dcm = contiguous(sun["dcm_ACH_N"], (3, 3))
    contiguous(sun["r_AO_N_m"], (3,))
    contiguous(sun["v_AO_N_mps"], (3,))
    np.testing.assert_allclose(dcm @ dcm.T, np.eye(3), atol=1e-15)
    np.testing.assert_allclose(np.linalg.norm(sun["r_AO_N_m"]), sun["d_m"], rtol=1e-15)
    np.testing.assert_allclose(out["r_ACH_m"], dcm @ r0, rtol=1e-14, atol=1e-9)  # the state in ACH: the rotation of r_N
    np.testing.assert_allclose(out["v_ACH_mps"], dcm @ v0, rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(dcm.T @ out["a_srp_ACH_mps2"], out["a_srp_N_mps2"], rtol=1e-14, atol=1e-24)
    np.testing.assert_allclose(np.linalg.norm(out["n_ACH"]), 1.0, rtol=1e-15)
    # The panel normal is the z axis of P: the quaternion's rotation applied to z.
    w, x, y, z = out["quat_ACH_P_wxyz"]
    z_P = np.array([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])
    np.testing.assert_allclose(z_P, out["n_ACH"], atol=1e-14)
    ref = c.reference
    err = out["element_errors"]
    assert abs(err[0] - (out["elements"]["a_m"] - ref["a_m"])) < 1e-9 and abs(err[1] - (out["elements"]["e"] - ref["e"])) < 1e-15


def test_run_and_campaign_columns():
    result = srpgnc.run(S2)
    t = result.trajectory["t_s"]
    assert np.all(np.diff(t) > 0)
    camp = srpgnc.campaign(SOURCE / "scenarios/campaigns/capture_8mmps.yaml", cases=3, jobs=1)
    np.testing.assert_array_equal(contiguous(camp.cases["case"], (3,)), np.arange(3))

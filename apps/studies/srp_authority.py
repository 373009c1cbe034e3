"""What the SRP cone can do, for transfer_bound.py (through the Python module srpgnc)."""
import numpy as np

import srpgnc


def cone_accelerations(spacecraft, d, alpha_max_deg, n_alpha, n_beta):
    """[m/s^2] the SRP accelerations (K, 3) in ACH of an n_alpha x n_beta grid of attitudes over the
    cone alpha <= alpha_max_deg at Sun distance d [m], for a scenario's `spacecraft` block."""
    params = {k: spacecraft[k] for k in ("sigma_m2_per_kg", "rho", "s", "eps_front", "eps_back")}
    alpha, beta = np.meshgrid(np.linspace(0, np.radians(alpha_max_deg), n_alpha),
                              np.linspace(-np.pi, np.pi, n_beta, endpoint=False))
    return srpgnc.optical_srp_acceleration(alpha.ravel(), beta.ravel(), d, params)


def orbit_velocities(a, e, i, omega, raan, mu, n=360):
    """[m/s] the velocities (n, 3) of an elliptic orbit at n equal steps of mean anomaly (equal
    time steps: their mean is the orbit average)."""
    f = srpgnc.true_anomaly_from_mean(np.linspace(0, 2 * np.pi, n, endpoint=False), e)
    elements = np.column_stack([np.full_like(f, v) for v in (a, e, i, omega, raan)] + [f])
    return srpgnc.cartesian_from_elements(elements, mu)[:, 3:]

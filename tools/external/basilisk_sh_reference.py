"""Reference accelerations of a degree-16 srpgnc coefficient file computed by Basilisk (an
independent implementation: Pines' formulation in Basilisk's SphericalHarmonicsGravityModel), for
the cross-tool check of tests/regression/gravity_fields_test.cpp. Run once; the output is committed
with its provenance (tests/regression/external/). Needs Basilisk from PyPI (`pip install bsk`), not
a dependency of srpgnc:

    python3 -m venv /tmp/bsk && /tmp/bsk/bin/pip install bsk==2.12.1
    /tmp/bsk/bin/python tools/external/basilisk_sh_reference.py data/bennu/bennu_radar_16x16.csv \
        > tests/regression/external/bennu_radar_16x16_basilisk.csv

The coefficient file is read here by its documented format (docs/gravity_file_format.md), not by
srpgnc.
"""
import sys, numpy as np
from Basilisk.simulation import sphericalHarmonicsGravityModel as shm
path = sys.argv[1]
mu = R = None
rows = []
for line in open(path):
    if line.startswith('#'):
        if 'mu_m3_per_s2' in line: mu = float(line.split('=')[1])
        if 'reference_radius_m' in line: R = float(line.split('=')[1])
        continue
    if not line.strip() or line[0].isalpha(): continue
    rows.append([float(x) for x in line.split(',')])
rows = np.array(rows)
N = int(rows[:, 0].max())
C = [[0.0] * (n + 1) for n in range(N + 1)]
S = [[0.0] * (n + 1) for n in range(N + 1)]
for n, m, c, s in rows[:, :4]:
    C[int(n)][int(m)] = c; S[int(n)][int(m)] = s
g = shm.SphericalHarmonicsGravityModel()
g.radEquator = R; g.muBody = mu; g.maxDeg = N
g.cBar = C; g.sBar = S
g.initializeParameters()
rng = np.random.default_rng(20261217)
pts = [np.array([0, 0, 600.0]), np.array([0, 0, -900.0]), np.array([350.0, 0, 0])]
for k in range(60):
    d = rng.normal(size=3); d /= np.linalg.norm(d)
    pts.append(d * rng.uniform(1.05 * R, 20 * R))
import Basilisk
print(f"# Accelerations of {path} (degree {N}, mu {mu} m^3/s^2, R {R} m) from Basilisk {Basilisk.__version__}")
print("# SphericalHarmonicsGravityModel.computeField(r, degree, True), body-fixed axes, m and m/s^2")
print("# written by tools/external/basilisk_sh_reference.py (points: seed 20261217, 1.05 R to 20 R, the poles)")
print("x_m,y_m,z_m,ax_mps2,ay_mps2,az_mps2")
for p in pts:
    a = np.array(g.computeField(list(p), N, True)).ravel()
    print(",".join(repr(float(v)) for v in list(p) + list(a)))

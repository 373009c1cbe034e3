# (101955) Bennu as the paper models it (Oguri & McMahon, Table 1), with the heliocentric orbit
# and the pole from the staged public data in $SRPGNC_SHARED_DIR/data/bennu (see third_party_notes.md).
name: Bennu
# Paper Table 1: mu_sb = 4.0e-9 km^3/s^2 (the measured value is 4.89; the paper's is kept).
mu_m3_per_s2: 4.0
# Paper Table 1: R_mean = 0.246 km.
radius_mean_m: 246.0
# Maximum vertex radius of the Nolan et al. 2013 radar shape (289.774 m), rounded up to the
# metre: the sphere that encloses the body (impact events, spherical-harmonic reference radius).
radius_circumscribing_m: 290.0
# Paper Table 1: T_rotation = 4.29 h (Horizons ROTPER = 4.2960610 h).
rotation_period_h: 4.29
pole:
  # bennu_v16.tpc (OSIRIS-REx PCK v1.6): RA 85.46097 deg, Dec -60.35860 deg, W0 140.68835 deg at J2000.
  model: iau_ra_dec
  ra_deg: 85.46097
  dec_deg: -60.35860
  prime_meridian_deg: 140.68835
  prime_meridian_epoch: "2000-01-01T12:00:00 TDB"
heliocentric_orbit:
  # JPL Horizons, solution sb-101955-118 (Farnocchia et al. 2021), ecliptic and mean equinox of
  # J2000, from $SRPGNC_SHARED_DIR/data/bennu/bennu_heliocentric_elements.txt.
  epoch: "2011-01-01T00:00:00 TDB"
  a_au: 1.1263910258948120
  e: 0.2037450762416414
  i_deg: 6.0349437702479403
  raan_deg: 2.060866195696420
  omega_deg: 66.22306084084298
  mean_anomaly_deg: 101.7039520024729
provenance: >
  mu, R_mean, T_rotation: Oguri & McMahon, Table 1. Pole: bennu_v16.tpc (DOI-USGS/ale copy of the
  OSIRIS-REx PCK v1.6). Elements: JPL Horizons page stored in shared/data (epoch JD 2455562.5 TDB).
  Circumscribing radius: max vertex radius of 101955bennu.tab (Nolan et al. 2013), rounded up.

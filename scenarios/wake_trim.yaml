# wake_trim: the E-7A trimmed at the default refuelling condition (FL250, 280 KCAS, 65 t, ISA, no
# wind; docs/references.md §6) in free air and at the contact position behind the KC-30A
# (190 t, same track and speed), in the committed default wake table. The boom section (model:
# none, its nominal geometry) gives the contact point and applies no loads.
# Expected outcome: `boomsim trim` prints both trims side by side. At contact (UARRSI on the nozzle
# of the nominal boom: pivot (-24.5, 0, 0) m, 30 deg down, 14.5 m) the downwash at the CG is
# 3.7 m/s (docs/references.md §4.4 estimates about 4), the relative wind comes about 1 deg from
# above, so the pitch attitude rises by about that angle (3.09 -> 4.12 deg) and the thrust by about
# W x 1 deg (42.9 -> 54.2 kN, +11.3 kN); the angle of attack to the air changes by 0.015 deg only.
# More figures: docs/wake.md.
# `boomsim run` flies the free-air trim hands off from 100 m behind the tanker (its CG level with
# the tanker's, clear of its hulls), untrimmed for the wake: it pitches up and climbs about 100 m
# while falling back about 220 m, then the slow pitch oscillation (the phugoid) takes it about
# 100 m below its start height by 60 s (Scenarios.WakeTrimStartsClearAndDriftsInTheWake).
# Measured (asserted by tests/e2e/scenario_figures_test.cpp; "command: summary key = value"):
#   trim: at_contact.v_OB_wake_mps.2 = 3.694 +- 0.005
#   trim: free_air.theta_rad = 0.05390 +- 0.00002
#   trim: at_contact.trim.theta_rad = 0.07192 +- 0.00002
#   trim: free_air.thrust_N = 42874 +- 50
#   trim: at_contact.trim.thrust_N = 54154 +- 50
#   trim: at_contact.trim.alpha_rad = 0.05416 +- 0.00002
name: wake_trim
simulation:
  duration_s: 60
ownship:
  aircraft: assets/aircraft/e7a.yaml
  mass_kg: 65000
  altitude_ft: 25000
  speed_kcas: 280
  heading_deg: 0
atmosphere:
  wind_W_mps: [0, 0, 0]
tanker:
  path: straight
  start_north_m: 100        # 100 m ahead of the ownship (the contact trim does not depend on it)
  speed_kcas: 280
  altitude_ft: 25000
  heading_deg: 0
  mass_kg: 190000
  mesh: ../assets/meshes/kc30a.glb   # its hulls: the ownship must start clear of them
  wake:
    table: ../assets/wake/kc30a_fl250_280kcas_190t.wake
    fade_distance_m: 50
boom:
  model: none   # the nominal boom gives the contact point; no boom loads (the ownship flies free)

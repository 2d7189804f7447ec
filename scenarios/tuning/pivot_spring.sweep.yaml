# The worked example of docs/tuning.md, step 4: the pivot's pitch spring at the fitted telescope
# (K_x 3312 N/m, B_x 17884 N s/m): the slow heave mode it must stabilise and the 4 s pitch-heave
# mode it destabilises.
#   build/boomsim sweep scenarios/tuning/pivot_spring.sweep.yaml --out out/pivot_spring
sweep:
  scenario: ../latched_thrust_step.yaml
  set: {boom.K_x_N_per_m: 3311.8827, boom.B_x_Ns_per_m: 17884.235}
  axes:
    boom.K_rtheta_Nm_per_rad: {logspace: [1.0e5, 1.0e6, 9]}
  metrics: [surge_excursion_m, uarrsi_offset_max_z_m, boom_force_max_N, disconnects,
            disconnect_causes]
  modes: [surge, heave 2, heave 3]

# The worked example of docs/tuning.md, step 2: the latched thrust step over the telescope's spring
# and damper, a 5 x 5 grid, with the surge and heave modes of every run.
#   build/boomsim sweep scenarios/tuning/thrust_step_kx_bx.sweep.yaml --out out/thrust_step_kx_bx
sweep:
  scenario: ../latched_thrust_step.yaml
  axes:
    boom.K_x_N_per_m: {logspace: [1000, 16000, 5]}
    boom.B_x_Ns_per_m: {logspace: [5000, 80000, 5]}
  metrics: [surge_excursion_m, uarrsi_offset_max_z_m, boom_force_max_N, boom_moment_max_Nm,
            time_latched_s, disconnects, disconnect_causes]
  modes: [surge]

# The workbench's throughput benchmark (scripts/bench-sweep.sh): a 1,000-run Latin hypercube of the
# 60 s latched thrust step over the nine boom parameters, analytical boom.
sweep:
  name: lhs_nine_1000
  scenario: ../../scenarios/latched_thrust_step.yaml
  design: lhs
  samples: 1000
  seed: 2026
  axes:
    boom.K_rtheta_Nm_per_rad: {uniform: [1.0e5, 2.0e6]}
    boom.B_rtheta_Nms_per_rad: {uniform: [1.0e6, 4.0e6]}
    boom.K_rpsi_Nm_per_rad: {uniform: [1.0e5, 2.0e6]}
    boom.B_rpsi_Nms_per_rad: {uniform: [1.0e6, 4.0e6]}
    boom.K_x_N_per_m: {loguniform: [1000, 8000]}
    boom.B_x_Ns_per_m: {loguniform: [5000, 40000]}
    boom.F_rmpinit: {uniform: [0.1, 1.0]}
    boom.M_rmpinit: {uniform: [0.1, 1.0]}
    boom.t_rmp_s: {uniform: [0.5, 4.0]}
  metrics: [surge_excursion_m, uarrsi_offset_max_x_m, uarrsi_offset_max_z_m, boom_force_max_N,
            boom_moment_max_Nm, time_latched_s, disconnects, disconnect_causes]

# A Latin hypercube over the nine boom parameters on the latched thrust step: which combinations
# hold the receiver, and which disconnect.
#   build/boomsim sweep scenarios/tuning/latched_thrust_step_lhs.sweep.yaml --out out/lhs
sweep:
  scenario: ../latched_thrust_step.yaml
  design: lhs
  samples: 200
  seed: 1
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

# The worked example of docs/tuning.md, step 3: a firmer surge. The telescope's spring and damper
# that give the latched surge mode a natural frequency of 0.22 rad/s (a 29 s period, against 36 s)
# and a damping ratio of 0.7.
#   build/boomsim fit scenarios/tuning/thrust_step_surge.fit.yaml --out out/thrust_step_surge
fit:
  scenario: ../latched_thrust_step.yaml
  parameters:
    boom.K_x_N_per_m: {start: 2000, min: 200, max: 50000}
    boom.B_x_Ns_per_m: {start: 15000, min: 1000, max: 200000}
  target:
    modes:
      surge: {wn_radps: 0.22, zeta: 0.7}

// The convergence table of docs/constraint-boom.md: force error against the exact massless
// reference, UARRSI drift and cost per internal step of the latched constraint boom, for physics
// rates 60..1000 Hz and boom masses 5..2000 kg (static tanker, standard surge/heave/sway steps,
// 10 s). Run: build/constraint_convergence [duration_s [mlcp|pgs ITERATIONS]]
// (the PGS variant is there to show why the direct solver was chosen).
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "aar/boom/rig/constraint_rig.hpp"

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 10.0;
  const bool pgs = argc > 2 && std::string(argv[2]) == "pgs";
  const int iterations = argc > 3 ? std::atoi(argv[3]) : 10;
  std::printf("solver: %s\n\n", pgs ? ("PGS, " + std::to_string(iterations) + " iterations").c_str()
                                    : "btMLCPSolver(btDantzigSolver)");
  std::printf(
      "| rate [Hz] | boom mass [kg] | force error (RMS rel.) | error / mass [1/kg] | "
      "max drift [m] | CPU us per step |\n|---|---|---|---|---|---|\n");
  for (double rate : {60.0, 120.0, 240.0, 480.0, 1000.0}) {
    for (double mass : {0.5, 5.0, 50.0, 500.0, 2000.0}) {
      aar::boom::RigParams p;
      p.rate_hz = rate;
      p.boom_mass_kg = mass;
      p.steps = aar::boom::standard_excitation();
      if (pgs) {
        p.solver = aar::SolverKind::kSequentialImpulse;
        p.solver_iterations = iterations;
      }
      aar::boom::ConstraintRig rig(p);
      // CPU time of this process: the machine is shared, wall time would count other jobs.
      const std::clock_t t0 = std::clock();
      rig.run(duration);
      const std::clock_t t1 = std::clock();
      const auto& s = rig.stats();
      const double us =
          1e6 * static_cast<double>(t1 - t0) / CLOCKS_PER_SEC / static_cast<double>(s.substeps);
      std::printf("| %.0f | %g | %.2e | %.2e | %.2e | %.1f |%s\n", rate, mass, s.force_rms_rel(),
                  s.force_rms_rel() / mass, s.max_drift_m, us, s.finite ? "" : " NaN");
    }
  }
  return 0;
}

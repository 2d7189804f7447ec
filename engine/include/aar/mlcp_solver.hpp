#pragma once
/// @file mlcp_solver.hpp
/// Bullet's direct constraint solver (btMLCPSolver with the Dantzig LCP), without two costs that
/// the profile of the latched constraint boom found in it (docs/performance.md, "Profile of the
/// latched run"); everything else is Bullet's own code:
///
/// 1. The split-impulse MLCP. With `m_splitImpulse` on (Bullet's default) btMLCPSolver solves a
///    second MLCP per substep for the penetration push impulses, on a copy of the matrix. Joint
///    rows never have a penetration right-hand side, so without contacts that right-hand side is
///    exactly zero, and so is Dantzig's answer to it (every row stays at x = 0 whatever its
///    bounds). MlcpSolver returns that zero without solving or copying; with contacts (a non-zero
///    right-hand side) it solves as Bullet does.
/// 2. Bilateral rows one pivot at a time. Joints mark their unbounded rows with +-SIMD_INFINITY
///    (DBL_MAX), but the Dantzig code only recognises +-BT_INFINITY (inf) as unbounded, so it
///    drives every row into the active set separately (an incremental LDL^T update and two
///    triangular solves per row). DantzigMlcp passes such bounds as true infinities, so Dantzig's
///    own set-up factorises all the bilateral rows at once (btFactorLDLT) and pivots only the
///    bounded ones (contacts, friction, limits). Same equations, same solution up to rounding; it
///    also keeps its scratch between calls instead of allocating per solve.
///
/// SolverKind::kMlcpDantzigStock keeps Bullet's btMLCPSolver(btDantzigSolver) for comparison.

#include <BulletDynamics/MLCPSolvers/btDantzigLCP.h>
#include <BulletDynamics/MLCPSolvers/btMLCPSolver.h>
#include <BulletDynamics/MLCPSolvers/btMLCPSolverInterface.h>

#include <vector>

namespace aar {

/// btDantzigSolver's solve (same acceptance test of the result), with bounds of magnitude
/// SIMD_INFINITY passed as infinite and no allocation per call once the sizes are reached.
class DantzigMlcp final : public btMLCPSolverInterface {
 public:
  bool solveMLCP(const btMatrixXu& A, const btVectorXu& b, btVectorXu& x, const btVectorXu& lo,
                 const btVectorXu& hi, const btAlignedObjectArray<int>& limitDependency,
                 int numIterations, bool useSparsity = true) override;

 private:
  std::vector<btScalar> A_, b_, x_, w_, lo_, hi_;
  std::vector<int> dependencies_;
  btDantzigScratchMemory scratch_;
};

/// btMLCPSolver that skips the split-impulse solve when its right-hand side is zero (above).
class MlcpSolver final : public btMLCPSolver {
 public:
  explicit MlcpSolver(btMLCPSolverInterface* solver) : btMLCPSolver(solver) {}

 protected:
  bool solveMLCP(const btContactSolverInfo& infoGlobal) override;
};

}  // namespace aar

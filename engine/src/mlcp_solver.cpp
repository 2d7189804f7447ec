#include "aar/mlcp_solver.hpp"

#include <algorithm>

namespace aar {

bool DantzigMlcp::solveMLCP(const btMatrixXu& A, const btVectorXu& b, btVectorXu& x,
                            const btVectorXu& lo, const btVectorXu& hi,
                            const btAlignedObjectArray<int>& limitDependency, int /*numIterations*/,
                            bool /*useSparsity*/) {
  const int n = b.rows();
  if (n == 0) {
    return true;
  }
  const auto un = static_cast<std::size_t>(n);
  // Dantzig works in place (it permutes A, b and the bounds): copies, kept between calls.
  const btScalar* Aptr = A.getBufferPointer();
  A_.assign(Aptr, Aptr + un * un);
  b_.resize(un);
  x_.resize(un);
  w_.assign(un, 0.0);
  lo_.resize(un);
  hi_.resize(un);
  dependencies_.resize(un);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    // Joints write "unbounded" as +-SIMD_INFINITY; Dantzig tests for +-BT_INFINITY.
    lo_[k] = lo[i] <= -SIMD_INFINITY ? -BT_INFINITY : lo[i];
    hi_[k] = hi[i] >= SIMD_INFINITY ? BT_INFINITY : hi[i];
    b_[k] = b[i];
    x_[k] = x[i];
    dependencies_[k] = limitDependency[i];
  }
  if (!btSolveDantzigLCP(n, A_.data(), x_.data(), b_.data(), w_.data(), 0, lo_.data(), hi_.data(),
                         dependencies_.data(), scratch_)) {
    return false;
  }
  // btDantzigSolver's acceptance test, as it is: a NaN in the solution, or an incoming x (the
  // warm start) beyond +-1000, makes btMLCPSolver fall back to its iterative solver.
  constexpr btScalar kAcceptableUpperLimit = 1000.0;
  for (int i = 0; i < n; ++i) {
    const btScalar xi = x_[static_cast<std::size_t>(i)];
    if (xi != xi || x[i] >= kAcceptableUpperLimit || x[i] <= -kAcceptableUpperLimit) {
      return false;
    }
  }
  for (int i = 0; i < n; ++i) {
    x[i] = x_[static_cast<std::size_t>(i)];
  }
  return true;
}

bool MlcpSolver::solveMLCP(const btContactSolverInfo& infoGlobal) {
  if (m_A.rows() == 0) {
    return true;
  }
  if (!m_solver->solveMLCP(m_A, m_b, m_x, m_lo, m_hi, m_limitDependencies,
                           infoGlobal.m_numIterations)) {
    return false;
  }
  if (!infoGlobal.m_splitImpulse) {
    return true;
  }
  bool zero_rhs = true;
  for (int i = 0; i < m_bSplit.rows() && zero_rhs; ++i) {
    zero_rhs = m_bSplit[i] == 0.0;
  }
  if (zero_rhs) {
    // Dantzig's solution for b = 0 is exactly x = 0 (no row ever leaves zero).
    m_xSplit.setZero();
    return true;
  }
  // The interface takes A by const reference: no copy of it is needed (btMLCPSolver makes one).
  return m_solver->solveMLCP(m_A, m_bSplit, m_xSplit, m_lo, m_hi, m_limitDependencies,
                             infoGlobal.m_numIterations);
}

}  // namespace aar

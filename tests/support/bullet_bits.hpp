#pragma once
// Bit-for-bit comparison of Bullet values, for tests that check a shortcut gives Bullet's own
// result exactly (+0 and -0, or two NaNs with different payloads, are told apart).

#include <LinearMath/btTransform.h>

#include <cstring>

namespace aar::test {

inline bool same_bits(const btVector3& a, const btVector3& b) {
  return std::memcmp(a.m_floats, b.m_floats, 3 * sizeof(btScalar)) == 0;
}

inline bool same_bits(const btTransform& a, const btTransform& b) {
  bool same = same_bits(a.getOrigin(), b.getOrigin());
  for (int i = 0; i < 3; ++i) {
    same = same && same_bits(a.getBasis()[i], b.getBasis()[i]);
  }
  return same;
}

}  // namespace aar::test

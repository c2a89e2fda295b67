#pragma once
// Parameters of the belt-drive model (P1 eq. 4–8, docs/design.md §4): the "drive" section of a
// belt project.

#include "flexteach/common/error.hpp"

namespace flexteach::belt {

struct BeltParams {
  double Kp = 15.0;        // 1/s, position loop gain
  double Kv = 0.0023;      // N·m·s/rad, servo amplifier velocity gain
  double J_M = 1.5e-5;     // kg·m², rotor + motor pulley
  double J_L = 2.0e-5;     // kg·m², load side
  double K_L = 51.3;       // N·m/rad, belt stiffness referred to the motor pulley
  double D_L = 5.2355e-4;  // N·m·s/rad, viscous damping of the load (may be 0)

  // Every field finite; Kp, Kv, J_M, J_L, K_L > 0; D_L >= 0. Messages use the prefix `drive.`.
  [[nodiscard]] Result<void> validate() const;
};

// Ω = √(K_L (1/J_M + 1/J_L)), rad/s: the belt mode of the two inertias without the servo
// (the free, open-loop belt frequency); the state scaling of docs/design.md §6 and the top of the
// default γ scans. Assumes validate() passed.
double freeBeltFrequency(const BeltParams& p);

}  // namespace flexteach::belt

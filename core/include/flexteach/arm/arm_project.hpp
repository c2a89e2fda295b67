#pragma once
// The arm sections of a project ("arm", "tip_motion", "ilt"). Owned by the arm area; this first
// version holds the physical parameters only and is extended by the arm issue.

#include "flexteach/common/error.hpp"

namespace flexteach::arm {

struct ArmParams {
  double E = 70e9;        // Pa, Young's modulus (aluminium)
  double rho = 2700.0;    // kg/m³
  double b = 0.0299;      // m, width (vertical)
  double h = 0.002;       // m, bending thickness
  double l = 1.0;         // m, length
  double c = 0.0;         // s, Kelvin–Voigt coefficient
  double M_p = 0.0;       // kg, payload mass
  double J_p = 0.0;       // kg·m², payload rotary inertia
  double gear_ratio = 5.0;

  [[nodiscard]] Result<void> validate() const;
};

struct ArmProject {
  ArmParams arm;
  [[nodiscard]] Result<void> validate() const { return arm.validate(); }
};

}  // namespace flexteach::arm

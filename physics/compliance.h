// Spring-damper parametrisation of MuJoCo 2.2.2 constraints in physical units, shared by the
// training envs and the executor: contacts, welds and joint limits configured in N/m and N s/m
// (notes in docs/physics.md: K = S / ((1-d) A), C = D / ((1-d) A) with A the constraint's inverse
// inertia from body_invweight0 / dof_invweight0, flat impedance d).
#pragma once

#include <mujoco/mujoco.h>

namespace sa::physics {

/// Flat-impedance solref for static stiffness `k` and damping `c` per constraint row, given the
/// impedance d and the summed inverse inertia `a` of the constrained bodies.
void SolrefForStiffness(double k_n_per_m, double c_ns_per_m, double d, double a, mjtNum* solref);
void FlatSolimp(double d, mjtNum* solimp);

/// A geom's contact spring-damper (stiffness per contact point), impedance and friction.
void SetGeomContact(mjModel* m, int geom, int other_body, double k_n_per_m, double c_ns_per_m,
                    double d, double friction);
/// A weld's translational stiffness/damping and its rotational stiffness in N m/rad (2.2.2:
/// rotational stiffness = torquescale * K / 4 regardless of inertia).
void SetWeld(mjModel* m, int eq, double k_n_per_m, double c_ns_per_m, double d,
             double rot_k_nm_per_rad);
/// A limited joint's limit spring-damper (N/m for slides, N m/rad for hinges).
void SetJointLimit(mjModel* m, int joint, double k, double c, double d);

}  // namespace sa::physics

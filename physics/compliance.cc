#include "physics/compliance.h"

namespace sa::physics {

void SolrefForStiffness(double k, double c, double d, double a, mjtNum* solref) {
  solref[0] = -k * (1 - d) * a;
  solref[1] = -c * (1 - d) * a;
}

void FlatSolimp(double d, mjtNum* solimp) {
  solimp[0] = d;
  solimp[1] = d;
  solimp[2] = 0.001;
  solimp[3] = 0.5;
  solimp[4] = 2;
}

void SetGeomContact(mjModel* m, int geom, int other_body, double k, double c, double d,
                    double friction) {
  const int b = m->geom_bodyid[geom];
  const double a = m->body_invweight0[2 * b] + m->body_invweight0[2 * other_body];
  SolrefForStiffness(k, c, d, a, m->geom_solref + mjNREF * geom);
  FlatSolimp(d, m->geom_solimp + mjNIMP * geom);
  m->geom_friction[3 * geom] = friction;
}

void SetWeld(mjModel* m, int eq, double k, double c, double d, double rot_k) {
  const double a = m->body_invweight0[2 * m->eq_obj1id[eq]] + m->body_invweight0[2 * m->eq_obj2id[eq]];
  SolrefForStiffness(k, c, d, a, m->eq_solref + mjNREF * eq);
  FlatSolimp(d, m->eq_solimp + mjNIMP * eq);
  m->eq_data[mjNEQDATA * eq + 10] = 4.0 * rot_k / k;  // torquescale (2.2.2 weld: K_rot = ts K / 4)
}

void SetJointLimit(mjModel* m, int joint, double k, double c, double d) {
  const double a = m->dof_invweight0[m->jnt_dofadr[joint]];
  SolrefForStiffness(k, c, d, a, m->jnt_solref + mjNREF * joint);
  FlatSolimp(d, m->jnt_solimp + mjNIMP * joint);
}

}  // namespace sa::physics

#include "skills/reward.h"

#include <cmath>
#include <cstring>
#include <cstdarg>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace sa::skills {
namespace {

int Index(Axis a) { return static_cast<int>(a); }

char Upper(Axis a) { return "STU"[Index(a)]; }

bool PhaseActive(Phase phase, bool after_transition) {
  switch (phase) {
    case Phase::kAlways:
      return true;
    case Phase::kBeforeTransition:
      return !after_transition;
    case Phase::kAfterTransition:
      return after_transition;
  }
  return false;
}

// The two sides of one atom's comparison at this step.
struct AtomValue {
  double lhs = 0;
  double rhs = 0;
  bool holds = false;
  bool invalid = false;  // NaN, or an unseen visual feature: fail-safe
  const char* op = "";
  const char* unit = "N";
};

const char* PositionUnit(Axis a, Motion motion) {
  return a == Axis::kS && motion == Motion::kRotation ? "rad" : "m";
}

AtomValue Check(Atom atom, const Thresholds& th, const Measurements& m, Motion motion) {
  const int i = Index(atom.axis);
  AtomValue v;
  switch (atom.predicate) {
    case Predicate::kDragAboveCollision:
      v = {m.drag_minus_n[i], th.delta_collision_n, false, false, ">", "N"};
      v.holds = v.lhs > v.rhs;
      break;
    case Predicate::kDragBelowZero:
      v = {m.drag_minus_n[i], th.delta_zero_n, false, false, "<", "N"};
      v.holds = v.lhs < v.rhs;
      break;
    case Predicate::kDragAboveZero:
      v = {m.drag_minus_n[i], th.delta_zero_n, false, false, ">", "N"};
      v.holds = v.lhs > v.rhs;
      break;
    case Predicate::kDragAlongBelowZero:
      v = {m.drag_plus_n[i], th.delta_zero_n, false, false, "<", "N"};
      v.holds = v.lhs < v.rhs;
      break;
    case Predicate::kAtGoal:
      v = {std::fabs(m.position[i] - m.goal[i]), th.goal_tolerance[i], false, false, "<=",
           PositionUnit(atom.axis, motion)};
      v.holds = v.lhs <= v.rhs;
      break;
    case Predicate::kFeatureGap:
      v = {std::fabs(m.position[i] - m.feature[i]), th.delta_gap, false, false, ">",
           PositionUnit(atom.axis, motion)};
      v.holds = v.lhs > v.rhs;
      v.invalid = !m.feature_visible[i];
      break;
  }
  v.invalid = v.invalid || std::isnan(v.lhs) || std::isnan(v.rhs);
  return v;
}

// Appends printf-style text to a fixed buffer, never overflowing it.
class Writer {
 public:
  Writer(char* buf, size_t size) : buf_(buf), size_(size) { buf_[0] = '\0'; }
  void Append(const char* fmt, ...) __attribute__((format(printf, 2, 3))) {
    if (used_ + 1 >= size_) return;
    va_list args;
    va_start(args, fmt);
    int n = std::vsnprintf(buf_ + used_, size_ - used_, fmt, args);
    va_end(args);
    if (n > 0) used_ = std::min(size_ - 1, used_ + static_cast<size_t>(n));
  }
  void AppendAtom(Atom atom) {
    if (used_ + 1 >= size_) return;
    int n = FormatAtom(atom, buf_ + used_, size_ - used_);
    if (n > 0) used_ = std::min(size_ - 1, used_ + static_cast<size_t>(n));
  }

 private:
  char* buf_;
  size_t size_;
  size_t used_ = 0;
};

// The significant digits (3 or more) that print a measured value differently from its
// threshold, so a reason never reads "20 N > 20 N" (20.04 N against 20 N). Stack only.
int DigitsApart(double value, double threshold) {
  if (value == threshold) return 3;
  char a[40], b[40];
  for (int digits = 3; digits < 12; ++digits) {
    std::snprintf(a, sizeof a, "%.*g", digits, value);
    std::snprintf(b, sizeof b, "%.*g", digits, threshold);
    if (std::strcmp(a, b) != 0) return digits;
  }
  return 12;
}

// "F-t > delta-collision (23.1 N > 20 N)" or "S = goal-s (|S - goal-s| = 0.002 m <= 0.005 m)".
void AppendTerm(Writer& w, Atom atom, const AtomValue& v, const Measurements& m) {
  w.AppendAtom(atom);
  const char axis = Upper(atom.axis);
  const char low = AxisLetter(atom.axis);
  if (atom.predicate == Predicate::kFeatureGap && !m.feature_visible[Index(atom.axis)]) {
    w.Append(" (feature-%c not visible)", low);
    return;
  }
  if (std::isnan(v.lhs)) {
    w.Append(" (measurement is NaN)");
    return;
  }
  const char* op = v.holds ? v.op : (v.op[0] == '<' ? (v.op[1] ? ">" : ">=") : "<=");
  const int d = DigitsApart(v.lhs, v.rhs);
  if (atom.predicate == Predicate::kAtGoal) {
    w.Append(" (|%c - goal-%c| = %.*g %s %s %.3g %s)", axis, low, d, v.lhs, v.unit, op, v.rhs,
             v.unit);
  } else if (atom.predicate == Predicate::kFeatureGap) {
    w.Append(" (|%c - feature-%c| = %.*g %s %s %.3g %s)", axis, low, d, v.lhs, v.unit, op, v.rhs,
             v.unit);
  } else {
    w.Append(" (%.*g %s %s %.3g %s)", d, v.lhs, v.unit, op, v.rhs, v.unit);
  }
}

void WriteReason(const RewardProgram& p, const Thresholds& th, const Measurements& m,
                 const Evaluation& e, Writer& w) {
  if (e.penalty) {
    w.Append("penalty: ");
    const char* sep = "";
    for (int i = 0; i < p.num_penalties; ++i) {
      if (!(e.penalties_fired & (1u << i))) continue;
      w.Append("%s", sep);
      AppendTerm(w, p.penalties[i].atom, Check(p.penalties[i].atom, th, m, p.motion), m);
      sep = "; ";
    }
    if (e.reward) w.Append(" (the reward condition holds too)");
    return;
  }
  const bool all_met = e.reward_terms_met == (1u << p.num_reward) - 1;
  if (e.reward) {
    w.Append("reward: ");
  } else if (all_met) {
    w.Append("running: reward terms hold but NOT(AfterTransition)");
    return;
  } else {
    w.Append("running: not yet ");
  }
  const char* sep = "";
  for (int i = 0; i < p.num_reward; ++i) {
    if (!e.reward && (e.reward_terms_met & (1u << i))) continue;
    w.Append("%s", sep);
    AppendTerm(w, p.reward[i], Check(p.reward[i], th, m, p.motion), m);
    sep = e.reward ? " AND " : "; ";
  }
}

void CheckCapacity(int n, const std::string& skill) {
  if (n >= kMaxTerms) throw std::logic_error(skill + ": too many terms for a RewardProgram");
}

}  // namespace

void ValidateThresholds(const Thresholds& th) {
  if (!(th.delta_zero_n >= 0)) throw InputError("delta_zero_n must be >= 0");
  if (!(th.delta_collision_n > th.delta_zero_n)) {
    throw InputError("delta_collision_n (" + std::to_string(th.delta_collision_n) +
                     ") must be > delta_zero_n (" + std::to_string(th.delta_zero_n) + ")");
  }
  if (!(th.delta_gap >= 0)) throw InputError("delta_gap must be >= 0");
  for (double tol : th.goal_tolerance) {
    if (!(tol >= 0)) throw InputError("goal_tolerance entries must be >= 0");
  }
}

Thresholds ReadThresholds(ConfigReader& reader) {
  Thresholds th;
  th.delta_zero_n = reader.Double("delta_zero_n", th.delta_zero_n, 0);
  th.delta_collision_n = reader.PositiveDouble("delta_collision_n", th.delta_collision_n);
  th.delta_gap = reader.Double("delta_gap", th.delta_gap, 0);
  std::vector<double> tol = reader.Doubles(
      "goal_tolerance", {th.goal_tolerance[0], th.goal_tolerance[1], th.goal_tolerance[2]}, 3);
  for (int i = 0; i < kNumAxes; ++i) th.goal_tolerance[i] = tol[i];
  try {
    ValidateThresholds(th);
  } catch (const InputError& e) {
    reader.Fail("delta_collision_n", e.what());
  }
  return th;
}

void SetDragFromForce(const double f_env[3], const double s[3], const double t[3],
                      const double u[3], Measurements* m) {
  auto dot = [&](const double* a) { return f_env[0] * a[0] + f_env[1] * a[1] + f_env[2] * a[2]; };
  const double fs = dot(s), ft = std::fabs(dot(t)), fu = std::fabs(dot(u));
  m->drag_minus_n = {fs < 0 ? -fs : 0.0, ft, fu};
  m->drag_plus_n = {fs > 0 ? fs : 0.0, ft, fu};
}

int FormatAtom(Atom atom, char* buf, size_t size) {
  const char x = AxisLetter(atom.axis);
  const char X = Upper(atom.axis);
  switch (atom.predicate) {
    case Predicate::kDragAboveCollision:
      return std::snprintf(buf, size, "F-%c > delta-collision", x);
    case Predicate::kDragBelowZero:
      return std::snprintf(buf, size, "F-%c < delta-zero", x);
    case Predicate::kDragAboveZero:
      return std::snprintf(buf, size, "F-%c > delta-zero", x);
    case Predicate::kDragAlongBelowZero:
      return std::snprintf(buf, size, "F+%c < delta-zero", x);
    case Predicate::kAtGoal:
      return std::snprintf(buf, size, "%c = goal-%c", X, x);
    case Predicate::kFeatureGap:
      return std::snprintf(buf, size, "|%c - feature-%c| > delta-gap", X, x);
  }
  return std::snprintf(buf, size, "?");
}

RewardProgram Compile(const Skill& skill) {
  RewardProgram p;
  p.motion = skill.motion();
  std::snprintf(p.skill.data(), p.skill.size(), "%s", skill.name.c_str());
  bool phased = false;
  for (int a = 0; a < kNumAxes; ++a) {
    const Rule& rule = *skill.rules[a];
    for (const Clause& c : rule.clauses) {
      const Atom atom{c.atom.predicate, rule.along_motion ? Axis::kS : static_cast<Axis>(a)};
      phased |= c.phase != Phase::kAlways;
      if (c.effect == Effect::kPenalty) {
        CheckCapacity(p.num_penalties, skill.name);
        p.penalties[p.num_penalties++] = {c.phase, atom};
      } else {
        CheckCapacity(p.num_reward, skill.name);
        p.reward[p.num_reward++] = atom;
      }
    }
  }
  // Section 3.3: the current state persists for a finite interval, the transition occurs, then
  // the new state persists; a rule that tells the two intervals apart puts the goal after the
  // transition.
  p.reward_phase = phased ? Phase::kAfterTransition : Phase::kAlways;
  return p;
}

RewardProgram CompileSkill(std::string_view name_or_alias) {
  return Compile(FindSkill(name_or_alias));
}

Evaluation Evaluate(const RewardProgram& p, const Thresholds& th, const Measurements& m,
                    bool with_reason) {
  Evaluation e;
  for (int i = 0; i < p.num_penalties; ++i) {
    if (!PhaseActive(p.penalties[i].phase, m.after_transition)) continue;
    AtomValue v = Check(p.penalties[i].atom, th, m, p.motion);
    if (v.holds || v.invalid) e.penalties_fired |= static_cast<uint8_t>(1u << i);
  }
  for (int i = 0; i < p.num_reward; ++i) {
    AtomValue v = Check(p.reward[i], th, m, p.motion);
    if (v.holds && !v.invalid) e.reward_terms_met |= static_cast<uint8_t>(1u << i);
  }
  e.penalty = e.penalties_fired != 0;
  e.reward = p.num_reward > 0 && e.reward_terms_met == (1u << p.num_reward) - 1 &&
             PhaseActive(p.reward_phase, m.after_transition);
  if (with_reason) {
    Writer w(e.reason.data(), e.reason.size());
    WriteReason(p, th, m, e, w);
  }
  return e;
}

}  // namespace sa::skills

#include "executor/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#ifdef SA_HAVE_OPENMP
#include <omp.h>
#endif

#include "common/config.h"
#include "common/rng.h"
#include "executor/carrier.h"
#include "executor/plan.h"
#include "skills/frames.h"
#include "skills/reward.h"
#include "skills/taxonomy.h"

namespace sa::executor {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Free-space speeds, turn rate and contact creep: executor/plan.h (the plan uses them too).
// Rest after a reset, and before a grasp attaches.
constexpr double kSettleS = 0.3;
// After a release: the object has come to rest when it moves slower than this for kRestSteps
// control steps (0.5 s), judged at the latest after kReleaseSettleS.
constexpr double kRestSpeedMps = 0.01;
constexpr int kRestSteps = 10;
constexpr double kReleaseSettleS = 3.0;
// PC1-PC1: the settled error skips the start-up transient (settled_rmse_n).
constexpr int kSettledFromStep = 20;
// Steps beyond a contact skill's planned length before it times out.
constexpr int kTimeoutMarginSteps = 30;

/// Trial k's generator seed: from (seed, k) alone, so independent of threads and order.
uint64_t TrialSeed(uint64_t seed, uint64_t k) { return StreamSeed(seed, k); }

/// Uniform in the range [first, second) (common/rng.h: identical on every platform).
double UniformIn(Rng& rng, const Range& r) { return rng.Uniform(r.first, r.second); }

/// The skill's S transition: M>D means it ends pressing into a contact (A2).
bool EndsPressing(const std::string& skill) {
  if (skill.empty() || skill == "grasp" || skill == "release") return false;
  const skills::Skill& s = skills::FindSkill(skill);
  const skills::Transition t = s.transition(skills::Axis::kS);
  return t.from == skills::DState::kMaintenance && t.to == skills::DState::kDetachment;
}

/// Runs one trial. Owns nothing: the carrier (model copy, data, IK) is the thread's.
class TrialRunner {
 public:
  TrialRunner(const World& world, const TaskModel& model, const AgentSet& agents,
              const RunOptions& opt, Carrier* carrier)
      : world_(world), model_(model), agents_(agents), opt_(opt), c_(*carrier) {}

  TrialOutcome Run(int k, bool record) {
    TrialOutcome out;
    out.trial = k;
    record_ = record;
    Rng rng(TrialSeed(opt_.seed, static_cast<uint64_t>(k)));
    rng_ = &rng;
    // Placement: the scene off its nominal pose (the demonstration's), about the work site.
    nominal_ = world_.scene_pose();
    actual_ = TrialScenePose(world_, opt_, &rng);
    // The trial's own plan first (executor/plan.h): unreachable, the trial fails before a step.
    if (opt_.check_plan && CheckPlan(&out)) return out;
    c_.Reset(actual_, kSettleS);
    c_.SetContacts(20000, 0.002, 0.3);
    time_s_ = 0;
    held_.clear();
    held_body_ = -1;
    bias_valid_ = false;
    prev_skill_.clear();
    for (const Task& task : model_.tasks) {
      TaskOutcome t;
      t.index = task.index;
      t.skill = task.skill;
      t.written = task.written;
      t.where = task.where;
      const double t0 = time_s_;
      RunTask(task, &t);
      t.duration_s = time_s_ - t0;
      prev_skill_ = task.skill;
      const bool ok = t.success;
      out.tasks.push_back(std::move(t));
      if (!ok) {
        out.failed_task = task.index;
        out.failure = out.tasks.back().failure;
        break;
      }
    }
    out.success = out.failed_task < 0;
    const IkCounts& ik = c_.ik_counts();
    out.ik_tracking_solves = ik.tracking_solves;
    out.ik_global_resolves = ik.global_resolves;
    out.ik_unreachable = ik.unreachable;
    out.sim_time_s = time_s_;
    return out;
  }

 private:
  void RunTask(const Task& task, TaskOutcome* out) {
    if (task.is_grasp()) return Grasp(task, out);
    if (task.is_release()) return Release(task, out);
    if (!BaseSkillOf(task.skill).empty()) return ContactSkill(task, out);
    if (task.skill == "NC-PC-a") return ApproachToContact(task, out);
    if (task.skill == "PC-NC-a") return Detach(task, out);
    if (task.skill == "NC-NC") return Bring(task, out);
    out->failure = "no executor for skill " + task.skill;
  }

  /// True (and `out` failed with the plan's diagnosis) when the trial's plan is unreachable.
  bool CheckPlan(TrialOutcome* out) const {
    PlanOptions po;
    po.error_scale = opt_.error_scale;
    const Plan plan = PlanTasks(world_, model_, agents_, PlanPlacement{nominal_, actual_}, po);
    if (plan.reachable()) return false;
    out->failed_task = plan.first_unreachable()->index;
    out->failure = PlanDiagnosis(plan);
    out->success = false;
    return true;
  }

  // ---- Stepping and recording ---------------------------------------------------------------

  /// One control step toward `target`; records the step; false when IK refused it.
  bool StepTo(const Pose& target, Vec3* f_world, TaskOutcome* out, const Vec3& dir_est,
              double scene_value) {
    Vec3 f;
    const CarryStatus s = c_.Step(target, &f, nullptr);
    const bool ok = s == CarryStatus::kOk;
    if (!ok) out->failure = "IK unreachable";
    RecordStep(f, out, dir_est, scene_value, ok ? "running" : "failed: IK unreachable");
    *f_world = f - (bias_valid_ ? bias_ : Vec3::Zero());
    return ok;
  }

  void RecordStep(const Vec3& f_raw, TaskOutcome* out, const Vec3& dir_est, double scene_value,
                  const char* status) {
    time_s_ += c_.control_period_s();
    ++out->steps;
    if (!record_) return;
    const Vec3 f = f_raw - (bias_valid_ ? bias_ : Vec3::Zero());
    TaskStep st;
    st.time_s = time_s_;
    const Vec3 p = c_.ToolPose().pos;
    for (int i = 0; i < 3; ++i) {
      st.f_world[i] = f[i];
      st.dir_est[i] = dir_est[i];
      st.hand_pos[i] = p[i];
    }
    st.scene_value = scene_value;
    st.q.assign(c_.q_target().data(), c_.q_target().data() + c_.q_target().size());
    st.status = status;
    out->trace.push_back(std::move(st));
  }

  void MarkLast(TaskOutcome* out) {
    if (!record_ || out->trace.empty()) return;
    out->trace.back().status = out->success ? "succeeded" : "failed: " + out->failure;
  }

  /// The wrist F/T zero of a skill (section 4.3): the reading at its start, held still.
  void ReadBias() {
    if (bias_valid_ && EndsPressing(prev_skill_)) return;  // still pressing: keep the old zero
    Vec3 f;
    c_.Hold(2, &f);
    time_s_ += 2 * c_.control_period_s();
    bias_ = f;
    bias_valid_ = true;
  }

  /// Free-space motion to `goal`: a straight line at `speed` (IK tracking) when short, else a
  /// joint-space move to a global IK solution at half the joints' velocity limits (no
  /// Cartesian path through wrist singularities).
  /// In an NC-NC task: fails it if the held object touches the scene.
  bool TouchedInNoContact(TaskOutcome* out) {
    if (!no_contact_) return false;
    const std::string touch = HeldObjectContact();
    if (touch.empty()) return false;
    out->failure = "penalty: contact in NC-NC (" + touch + ")";
    return true;
  }

  bool MoveFree(const Pose& goal, double speed, TaskOutcome* out) {
    const FreeMotion motion = PlanFreeMotion(c_.hand_target(), goal, speed, c_.control_period_s());
    Vec3 f;
    if (motion.joint_space) {
      Eigen::VectorXd q_goal;
      if (!c_.SolveGlobal(goal, &q_goal)) {
        out->failure = "IK unreachable (free-space goal)";
        return false;
      }
      const Eigen::VectorXd q0 = c_.q_target();
      const int n = c_.JointMoveSteps(q_goal, 0.5);
      for (int i = 1; i <= n; ++i) {
        const double a = 0.5 - 0.5 * std::cos(kPi * i / n);  // smooth start and stop
        c_.StepJoints(q0 + a * (q_goal - q0), &f, nullptr);
        RecordStep(f, out, Vec3::Zero(), 0, "running");
        if (TouchedInNoContact(out)) return false;
      }
    } else {
      for (int i = 1; i <= motion.steps; ++i)
        if (!StepTo(motion.At(i), &f, out, Vec3::Zero(), 0) || TouchedInNoContact(out)) return false;
    }
    c_.Hold(4);
    time_s_ += 4 * c_.control_period_s();
    return true;
  }

  // ---- Hand operations ----------------------------------------------------------------------

  /// The physics of the grasp's contact skills, set before the hand closes so that nothing
  /// changes under load: the coupling the first contact skill was trained with, and the contact
  /// and grasp spring-dampers drawn once in its training ranges (one object, one contact).
  void SetGraspPhysics(const Task& grasp) {
    const SkillAgent* agent = nullptr;
    for (size_t i = grasp.index + 1; i < model_.tasks.size() && !agent; ++i) {
      if (model_.tasks[i].is_release()) break;
      agent = agents_.For(model_.tasks[i].skill);
    }
    if (!agent) return;
    c_.SetCoupling(agent->coupling_stiffness_n_per_m, agent->coupling_damping_ratio_s,
                   agent->wrist_stiffness_nm_per_rad);
    auto mid = [](const Range& r) { return 0.5 * (r.first + r.second); };
    const double k = opt_.randomize ? UniformIn(*rng_, agent->contact_stiffness_n_per_m)
                                    : mid(agent->contact_stiffness_n_per_m);
    const double mu = opt_.randomize ? UniformIn(*rng_, agent->friction) : mid(agent->friction);
    c_.SetContacts(k, agent->contact_damping_ratio_s, mu);
  }

  void Grasp(const Task& task, TaskOutcome* out) {
    SetGraspPhysics(task);
    // The demonstrated grasp carried to the object's actual pose (executor/plan.h).
    const GraspTargets g = GraspPoses(task, actual_);
    if (!MoveFree(g.pre, kFreeSpeedMps, out) || !MoveFree(g.grasp, kApproachSpeedMps, out)) {
      MarkLast(out);
      return;
    }
    c_.Hold(6);  // at rest before the hand closes
    time_s_ += 6 * c_.control_period_s();
    c_.Attach(task.object);
    held_ = task.object;
    held_body_ = mj_name2id(c_.model(), mjOBJ_BODY, held_.c_str());
    object_joint_ = ObjectJoint(task.object);
    c_.Hold(4);
    time_s_ += 4 * c_.control_period_s();
    out->success = true;
    MarkLast(out);
  }

  void Release(const Task& task, TaskOutcome* out) {
    const std::string released = held_;
    c_.Release(held_);
    c_.RestoreSceneContacts();  // it lands on the scene's own contacts, not the hand's spring
    held_.clear();
    held_body_ = -1;
    // Back off along the hand's own approach axis by default (executor/plan.h).
    out->success = MoveFree(WithdrawGoal(task, nominal_, c_.hand_target()), kApproachSpeedMps, out);
    if (out->success && !released.empty()) JudgeRelease(released, out);
    MarkLast(out);
  }

  /// The scene's verdict on a released object (docs/scenes.md): once at rest (speed below
  /// kRestSpeedMps for kRestSteps control steps, within kReleaseSettleS), its origin must lie in
  /// the scene's box site `goal_<object>` (half-sizes in the site's frame) and, if the scene
  /// gives the numeric `goal_<object>_upright_deg`, its z axis within that angle of the site's.
  /// Objects without a goal site (a drawer, a door) are not judged here.
  void JudgeRelease(const std::string& object, TaskOutcome* out) {
    const mjModel* m = c_.model();
    const mjData* d = c_.data();
    const int site = mj_name2id(m, mjOBJ_SITE, ("goal_" + object).c_str());
    const int body = mj_name2id(m, mjOBJ_BODY, object.c_str());
    if (site < 0 || body < 0) return;
    auto pos = [&] { return Vec3(Eigen::Map<const Vec3>(d->xpos + 3 * body)); };
    const double dt = c_.control_period_s();
    Vec3 prev = pos();
    double speed = 0;
    int still = 0;
    const int max_steps = static_cast<int>(std::ceil(kReleaseSettleS / dt));
    for (int k = 0; k < max_steps && still < kRestSteps; ++k) {
      Vec3 f;
      c_.Hold(1, &f);
      RecordStep(f, out, Vec3::Zero(), 0, "running");
      speed = (pos() - prev).norm() / dt;
      prev = pos();
      still = speed < kRestSpeedMps ? still + 1 : 0;
    }
    using RowMat = Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>;
    const Eigen::Map<const RowMat> r_site(d->site_xmat + 9 * site), r_body(d->xmat + 9 * body);
    const Vec3 local =
        r_site.transpose() * (pos() - Vec3(Eigen::Map<const Vec3>(d->site_xpos + 3 * site)));
    out->scene_measure = local.norm();  // m from the goal's centre
    char why[160] = "";
    int off_axis = -1;
    for (int i = 0; i < 3; ++i)
      if (std::fabs(local[i]) > m->site_size[3 * site + i]) off_axis = i;
    const int up = mj_name2id(m, mjOBJ_NUMERIC, ("goal_" + object + "_upright_deg").c_str());
    const double tilt = skills::AngleDeg(r_body.col(2), r_site.col(2));
    if (still < kRestSteps) {
      std::snprintf(why, sizeof why, "scene: %s still moving after %.1f s (%.2f m/s)",
                    object.c_str(), kReleaseSettleS, speed);
    } else if (off_axis >= 0) {
      std::snprintf(why, sizeof why, "scene: %s came to rest outside goal_%s (%.0f mm off along %c)",
                    object.c_str(), object.c_str(),
                    1e3 * (std::fabs(local[off_axis]) - m->site_size[3 * site + off_axis]),
                    "xyz"[off_axis]);
    } else if (up >= 0 && tilt > m->numeric_data[m->numeric_adr[up]]) {
      std::snprintf(why, sizeof why, "scene: %s rests tilted (%.0f deg > %.0f)", object.c_str(),
                    tilt, m->numeric_data[m->numeric_adr[up]]);
    }
    if (why[0]) {
      out->success = false;
      out->failure = why;
    }
  }

  /// NC-NC (the state "no contact"): the first touch of the held object on the scene, as
  /// "object_geom touched fixture_geom", or "" when it touches nothing.
  std::string HeldObjectContact() const {
    if (held_body_ < 0) return "";
    const mjModel* m = c_.model();
    const mjData* d = c_.data();
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& con = d->contact[i];
      const bool h1 = c_.Below(m->geom_bodyid[con.geom1], held_body_);
      const bool h2 = c_.Below(m->geom_bodyid[con.geom2], held_body_);
      if (h1 == h2) continue;
      const int fixture = h1 ? con.geom2 : con.geom1, own = h1 ? con.geom1 : con.geom2;
      if (!c_.InScene(m->geom_bodyid[fixture])) continue;
      auto name = [&](int g) {
        const char* n = mj_id2name(m, mjOBJ_GEOM, g);
        return std::string(n ? n : "geom " + std::to_string(g));
      };
      return name(own) + " touched " + name(fixture);
    }
    return "";
  }

  // ---- Classical skills without an RL agent (paper section 3.4) -------------------------------

  /// Steps along `dir` (world) at the step speed with the 3-step ramp until the library's
  /// termination of `skill` holds (goal `goal_m` along dir), or `limit_m` is passed.
  /// `slow_from_m`: from this commanded distance on, creep at kContactStepM per step (a contact
  /// is expected there: the step into it must not overshoot delta-zero by much).
  void LinearSkill(const std::string& skill, const Vec3& dir, double goal_m, double limit_m,
                   double slow_from_m, TaskOutcome* out) {
    ReadBias();
    const skills::RewardProgram program = skills::CompileSkill(skill);
    skills::Thresholds th;
    th.delta_zero_n = 3.0;  // the paper's real-robot value (section 4.3.1)
    skills::AgentConfig steps;  // the agents' step and ramp
    Vec3 t, u;
    skills::Perpendiculars(dir, &t, &u);
    const Vec3 start = c_.ToolPose().pos;
    Pose target = c_.hand_target();
    double commanded = 0, sum_abs = 0, peak = 0;
    for (int k = 0;; ++k) {
      const double len =
          commanded >= slow_from_m ? kContactStepM : skills::StepLength(steps, k);
      commanded += len;
      target.pos += len * dir;
      Vec3 f;
      if (!StepTo(target, &f, out, dir, 0)) break;
      sum_abs += f.norm();
      peak = std::max(peak, f.norm());
      const double travel = (c_.ToolPose().pos - start).dot(dir);
      const skills::Evaluation e = skills::CheckStep(program, th, f, dir, t, u, travel, goal_m,
                                                     steps.step_m, /*with_reason=*/false);
      if (e.penalty) {
        out->failure = skills::CheckStep(program, th, f, dir, t, u, travel, goal_m, steps.step_m,
                                         /*with_reason=*/true)
                           .Reason();
        break;
      }
      if (e.reward) {
        out->success = true;
        break;
      }
      if (commanded > limit_m) {
        out->failure = skill + ": goal not reached within " +
                       std::to_string(static_cast<int>(std::lround(limit_m * 1000))) + " mm";
        break;
      }
    }
    out->mean_abs_force_n = sum_abs / std::max(1, out->steps);
    out->peak_force_n = peak;
    // A contact made too hard (the place: the paper's "peak contact force stays below
    // delta-collision") fails the skill even though the force then says "contact".
    if (out->success && peak > th.delta_collision_n) {
      out->success = false;
      char why[96];
      std::snprintf(why, sizeof why, "penalty: |f| > delta-collision at contact (%.1f N > %.0f N)",
                    peak, th.delta_collision_n);
      out->failure = why;
    }
    MarkLast(out);
  }

  void ApproachToContact(const Task& task, TaskOutcome* out) {
    // NC-PC-a (PTG13): along attach_direction toward the demonstrated end; the force decides.
    const LinearSkillPath p = LinearSkillPathOf(task, nominal_);
    LinearSkill("NC-PC-a", p.dir, p.goal_m, p.limit_m, p.slow_from_m, out);
  }

  void Detach(const Task& task, TaskOutcome* out) {
    // PC-NC-a (PTG11): along detach_direction until the drag force is gone.
    const LinearSkillPath p = LinearSkillPathOf(task, nominal_);
    LinearSkill("PC-NC-a", p.dir, p.goal_m, p.limit_m, p.slow_from_m, out);
  }

  void Bring(const Task& task, TaskOutcome* out) {
    // NC-NC (PTG12): the demonstrated via-points, position only (rule A1), in the state "no
    // contact" throughout: what the hand carries must touch nothing (MoveFree checks each step).
    no_contact_ = true;
    Pose goal = c_.hand_target();
    bool ok = true;
    for (const Vec3& via : task.hand_trajectory) {
      goal.pos = ToWorld(nominal_, via);
      if (!(ok = MoveFree(goal, kFreeSpeedMps, out))) break;
    }
    if (ok) {
      goal.pos = ToWorld(nominal_, task.end_position);
      out->success = MoveFree(goal, kFreeSpeedMps, out);
    }
    no_contact_ = false;
    MarkLast(out);
  }

  // ---- Contact skills driven by trained agents (paper sections 4.2, 4.3) ---------------------

  void ContactSkill(const Task& task, TaskOutcome* out) {
    const SkillAgent* agent = agents_.For(task.skill);
    if (!agent || !agent->controller) {
      out->failure = "no agent for " + task.skill;
      return;
    }
    const skills::AgentConfig& cfg = agent->agent;
    // The demonstration's error: its directions turned by an angle in the trained range.
    const double max_err = opt_.error_scale * agent->max_error_deg;
    const double err_deg = opt_.fixed_error_deg >= 0 ? opt_.fixed_error_deg
                           : opt_.randomize          ? rng_->Uniform(0, max_err)
                                                     : 0.0;
    const double phi = opt_.randomize ? rng_->Uniform(0, 2 * kPi) : 0.0;
    out->error_angle_deg = err_deg;
    ReadBias();

    const Vec3 hand0 = c_.hand_target().pos;
    const Quat q0 = c_.hand_target().quat;
    // The agent's frame, demonstration and goal from the demonstrated parameters
    // (executor/plan.h: the plan derives the skill's path with the same function).
    const ContactSkillSetup setup =
        SetUpContactSkill(task, *agent, nominal_, hand0, err_deg, phi);
    using Base = SkillBase;
    const Base base = setup.base;  // decoded once (no string compare per step)
    const SkillFrame& frame = setup.frame;
    const skills::Demonstration& demo = setup.demo;
    const Vec3& axis_w = setup.axis_w;  // RV-RV family: the demonstrated hinge
    const Vec3& center_w = setup.center_w;
    const double goal_s = setup.goal_s, tol_s = setup.tol_s;
    const int planned_steps = setup.planned_steps;
    skills::AgentConfig run_cfg = cfg;
    const skills::AgentSpec spec = skills::MakeAgentSpec(run_cfg);
    std::vector<double> obs(spec.obs_dim), act(spec.act_dim);
    skills::AgentState state;
    const Quat q0_agent = (Quat(frame.r.transpose()) * q0).normalized();
    skills::BeginEpisode(run_cfg, Vec3::Zero(), q0_agent, demo, &state, obs.data());
    std::unique_ptr<policies::Controller> ctrl = agent->controller->Clone();
    ctrl->Reset();

    const skills::RewardProgram program = skills::CompileSkill(task.skill);
    skills::Thresholds th;
    const bool variant = task.skill != agent->base_skill;
    th.delta_zero_n = variant ? agent->variant_delta_zero_n : agent->delta_zero_n;
    th.delta_collision_n = agent->delta_collision_n;
    const int limit = planned_steps + kTimeoutMarginSteps;
    const double joint0 = ObjectJointValue();
    double sum_abs = 0, peak = 0, sq = 0, sq_settled = 0;
    int n_settled = 0;
    double commanded_travel = 0;
    const Vec3 tool0 = c_.ToolPose().pos;
    StripCoverage coverage(*this);
    for (int t = 0; t < limit; ++t) {
      ctrl->Act(obs.data(), act.data());
      const skills::AgentMove move = skills::DecodeAction(run_cfg, act.data(), &state);
      commanded_travel += move.step_m;
      Pose target{frame.ToWorld(move.p_to), frame.QuatToWorld(move.q_to)};
      // The arm turns the flange toward the agent's commanded orientation at a bounded rate: a
      // turn about the grasp centre swings the arm's links (a flange may sit 0.2 m behind
      // it) and a step turn shook the hand; the soft wrist of the turning skills absorbs the lag.
      target.quat = LimitTurn(c_.hand_target().quat, target.quat);
      const Vec3 est_w = frame.r * (base == Base::kWipe ? state.n : state.c);
      Vec3 f;
      const bool ok = StepTo(target, &f, out, est_w, ObjectJointValue());
      const Vec3 f_agent = frame.r.transpose() * f;
      skills::Observe(run_cfg, f_agent, &state, obs.data());
      if (!ok) break;
      const double mag = f.norm();
      sum_abs += mag;
      peak = std::max(peak, mag);
      // The skill's conditions in the frame the agent knows (its estimate, not the truth).
      Vec3 s, tt, u;
      double pos_s = 0;
      const Vec3 tool = c_.ToolPose().pos;
      if (base == Base::kPrismatic) {
        s = frame.r * state.c;
        skills::Perpendiculars(s, &tt, &u);
        pos_s = (tool - tool0).dot(s);
      } else if (base == Base::kRevolute) {
        s = frame.r * state.c;
        u = axis_w;
        tt = u.cross(s).normalized();
        pos_s = TurnAngle(axis_w, center_w, tool0, tool);
      } else {
        s = frame.r * state.d;
        u = frame.r * state.n;
        tt = u.cross(s);
        pos_s = commanded_travel;  // as training: the planned path's commanded travel
        const double e = f.dot(u) - cfg.target_force_n;
        sq += e * e;
        if (t >= kSettledFromStep) {
          sq_settled += e * e;
          ++n_settled;
        }
        coverage.Add(tool, f.dot(u) > th.delta_zero_n);
      }
      if (mag > agent->safety_stop_n) {
        out->failure = "safety stop |f| > " + std::to_string(static_cast<int>(agent->safety_stop_n)) + " N";
        break;
      }
      // The reason text is formatted only when a penalty fired.
      const skills::Evaluation e =
          skills::CheckStep(program, th, f, s, tt, u, pos_s, goal_s, tol_s, /*with_reason=*/false);
      if (!e.penalty && base == Base::kWipe &&
          std::floor(std::fabs(f.dot(u) - cfg.target_force_n) / cfg.f_step_n) > cfg.f_max) {
        out->failure = "penalty: f_desk > f_max (F-u > delta-collision)";
        break;
      }
      if (e.penalty) {
        out->failure =
            skills::CheckStep(program, th, f, s, tt, u, pos_s, goal_s, tol_s, /*with_reason=*/true)
                .Reason();
        break;
      }
      if (e.reward) {
        out->success = true;
        break;
      }
    }
    if (!out->success && out->failure.empty())
      out->failure = "time-out after " + std::to_string(limit) + " steps";
    const int n = std::max(1, out->steps);
    out->mean_abs_force_n = sum_abs / n;
    out->peak_force_n = peak;
    if (base == Base::kWipe) {
      out->force_rmse_n = std::sqrt(sq / n);
      out->settled_rmse_n = n_settled ? std::sqrt(sq_settled / n_settled)
                                      : std::numeric_limits<double>::quiet_NaN();
      out->scene_measure = coverage.Fraction();
    } else {
      // The estimate against the true direction at the hand: the scene's own constraint.
      out->final_dir_error_deg = skills::AngleDeg(frame.r * state.c, TrueDirection(frame.r * state.c));
      out->scene_measure = ObjectJointValue() - joint0;
      if (object_joint_ >= 0 && c_.model()->jnt_type[object_joint_] == mjJNT_HINGE)
        out->scene_measure /= kDeg;
    }
    JudgeByScene(task, out);
    MarkLast(out);
  }

  /// The scene's verdict on top of the agent's own termination: the drawer moved by the
  /// demonstrated travel (90%), closed onto its stop (5 mm), the door opened to the
  /// demonstrated angle (5 deg), the strip covered (90%).
  /// The measured values go in parentheses: FailureKind drops them, so each verdict counts as
  /// one kind of failure.
  void JudgeByScene(const Task& task, TaskOutcome* out) const {
    if (!out->success) return;
    const double m = out->scene_measure;
    if (std::isnan(m)) return;
    std::string why;
    if (task.skill == "OP-PR" || task.skill == "PR-OP") {
      const double want = (task.end_position - task.start_position).norm();
      if (task.skill == "OP-PR" && std::fabs(m) < 0.9 * want)
        why = "drawer moved short of the demonstrated travel (" + Mm(std::fabs(m)) + " of " +
              Mm(want) + ")";
      if (task.skill == "PR-OP" && ObjectJointDistanceToLimit() > 0.005)
        why = "drawer stopped before its stop (" + Mm(ObjectJointDistanceToLimit()) + " short)";
    } else if (task.skill == "OR-RV") {
      if (std::fabs(m) < task.goal_angle_deg - 5)
        why = "door opened short of the demonstrated angle (" +
              std::to_string(std::lround(std::fabs(m))) + " deg of " +
              std::to_string(std::lround(task.goal_angle_deg)) + ")";
    } else if (task.skill == "PC1-PC1") {
      if (m < 0.9) why = "strip covered short of 90% (" + std::to_string(std::lround(100 * m)) + "%)";
    }
    if (!why.empty()) {
      out->success = false;
      out->failure = "scene: " + why;
    }
  }

  static std::string Mm(double m) { return std::to_string(std::lround(m * 1000)) + " mm"; }

  // ---- The scene's truth --------------------------------------------------------------------

  int ObjectJoint(const std::string& body_name) const {
    const mjModel* m = c_.model();
    const int b = mj_name2id(m, mjOBJ_BODY, body_name.c_str());
    if (b < 0 || m->body_jntnum[b] != 1) return -1;
    const int j = m->body_jntadr[b];
    return (m->jnt_type[j] == mjJNT_SLIDE || m->jnt_type[j] == mjJNT_HINGE) ? j : -1;
  }
  double ObjectJointValue() const {
    if (object_joint_ < 0) return 0;
    return c_.data()->qpos[c_.model()->jnt_qposadr[object_joint_]];
  }
  double ObjectJointDistanceToLimit() const {
    const mjModel* m = c_.model();
    if (object_joint_ < 0 || !m->jnt_limited[object_joint_]) return 0;
    const double q = ObjectJointValue();
    return std::min(std::fabs(q - m->jnt_range[2 * object_joint_]),
                    std::fabs(q - m->jnt_range[2 * object_joint_ + 1]));
  }
  /// The direction the grasped object's joint lets the tool move (the true S), signed like `c`.
  Vec3 TrueDirection(const Vec3& c) const {
    const mjModel* m = c_.model();
    const mjData* d = c_.data();
    if (object_joint_ < 0) return c;
    const Vec3 axis(d->xaxis[3 * object_joint_], d->xaxis[3 * object_joint_ + 1],
                    d->xaxis[3 * object_joint_ + 2]);
    Vec3 dir = axis;
    if (m->jnt_type[object_joint_] == mjJNT_HINGE) {
      const Vec3 anchor(d->xanchor[3 * object_joint_], d->xanchor[3 * object_joint_ + 1],
                        d->xanchor[3 * object_joint_ + 2]);
      dir = axis.cross(c_.ToolPose().pos - anchor);
    }
    dir.normalize();
    return dir.dot(c) >= 0 ? dir : Vec3(-dir);
  }

  /// Coverage of the scene's geom `strip` by the tool's path while in contact: the fraction of
  /// the strip's length (its longest axis) between the extremes of the contact path inside the
  /// strip's height band.
  class StripCoverage {
   public:
    explicit StripCoverage(const TrialRunner& r) {
      const mjModel* m = r.c_.model();
      geom_ = mj_name2id(m, mjOBJ_GEOM, "strip");
      if (geom_ < 0) return;
      const mjData* d = r.c_.data();
      int axis = 0;
      for (int i = 1; i < 3; ++i)
        if (m->geom_size[3 * geom_ + i] > m->geom_size[3 * geom_ + axis]) axis = i;
      half_len_ = m->geom_size[3 * geom_ + axis];
      int band = -1;  // the second-largest half-size: the strip's height
      for (int i = 0; i < 3; ++i)
        if (i != axis && (band < 0 || m->geom_size[3 * geom_ + i] > m->geom_size[3 * geom_ + band]))
          band = i;
      half_band_ = m->geom_size[3 * geom_ + band];
      for (int i = 0; i < 3; ++i) {
        center_[i] = d->geom_xpos[3 * geom_ + i];
        axis_[i] = d->geom_xmat[9 * geom_ + 3 * i + axis];
        band_axis_[i] = d->geom_xmat[9 * geom_ + 3 * i + band];
      }
    }
    void Add(const Vec3& p, bool contact) {
      if (geom_ < 0 || !contact) return;
      // The eraser's pad (some cm wide) covers the band when the tool is inside it.
      if (std::fabs((p - center_).dot(band_axis_)) > half_band_ + 0.02) return;
      const double x = std::clamp((p - center_).dot(axis_), -half_len_, half_len_);
      lo_ = std::min(lo_, x);
      hi_ = std::max(hi_, x);
    }
    double Fraction() const {
      if (geom_ < 0) return std::numeric_limits<double>::quiet_NaN();
      return hi_ > lo_ ? (hi_ - lo_) / (2 * half_len_) : 0.0;
    }

   private:
    int geom_ = -1;
    double half_len_ = 0, half_band_ = 0, lo_ = 1e9, hi_ = -1e9;
    Vec3 center_ = Vec3::Zero(), axis_ = Vec3::UnitX(), band_axis_ = Vec3::UnitZ();
  };

  static Vec3 ToWorld(const Pose& scene, const Vec3& p) { return SceneToWorld(scene, p); }

  const World& world_;
  const TaskModel& model_;
  const AgentSet& agents_;
  const RunOptions& opt_;
  Carrier& c_;
  Rng* rng_ = nullptr;
  bool record_ = false;
  Pose nominal_, actual_;
  double time_s_ = 0;
  std::string held_;
  int held_body_ = -1;       // its body (-1: nothing held)
  bool no_contact_ = false;  // an NC-NC task runs: the held object must touch nothing
  int object_joint_ = -1;
  Vec3 bias_ = Vec3::Zero();
  bool bias_valid_ = false;
  std::string prev_skill_;
};

}  // namespace

std::string BaseSkillOf(const std::string& skill) {
  if (skill == "PR-PR" || skill == "OP-PR" || skill == "PR-OP") return "PR-PR";
  if (skill == "RV-RV" || skill == "OR-RV" || skill == "RV-OR") return "RV-RV";
  if (skill == "PC1-PC1") return "PC1-PC1";
  return "";
}

const SkillAgent* AgentSet::For(const std::string& skill) const {
  const std::string base = BaseSkillOf(skill);
  for (const SkillAgent& a : agents)
    if (a.base_skill == base) return &a;
  return nullptr;
}

std::vector<std::string> GraspedObjects(const TaskModel& model) {
  std::vector<std::string> objects;
  for (const Task& t : model.tasks)
    if (t.is_grasp() && std::find(objects.begin(), objects.end(), t.object) == objects.end())
      objects.push_back(t.object);
  return objects;
}

RunResult RunTasks(const std::shared_ptr<const World>& world, const TaskModel& model,
                   const AgentSet& agents, const RunOptions& opt) {
  RunResult res;
  res.task_model = model.file;
  res.robot = world->robot().name();
  res.agents = agents.kind;
  res.options = opt;
  res.trials.resize(std::max(0, opt.trials));
  double period = 0.05;
  for (const SkillAgent& a : agents.agents) period = a.control_period_s;
  const auto t0 = std::chrono::steady_clock::now();
#ifdef SA_HAVE_OPENMP
  const int threads = std::max(1, std::min(opt.threads, opt.trials));
#pragma omp parallel num_threads(threads)
#endif
  {
    Carrier carrier(world, period);
    TrialRunner runner(*world, model, agents, opt, &carrier);
#ifdef SA_HAVE_OPENMP
#pragma omp for schedule(dynamic, 1)
#endif
    for (int k = 0; k < opt.trials; ++k) {
      const auto s0 = std::chrono::steady_clock::now();
      const bool record = k < opt.record_trials;
      if (record && opt.on_physics_step) {
        // The step counter lives in the hook itself (the hook outlives this block).
        const double dt = carrier.model()->opt.timestep;
        carrier.set_substep_hook([&opt, k, step = 0, dt](const mjModel* m, const mjData* d) mutable {
          opt.on_physics_step(k, ++step * dt, m, d);
        });
      } else {
        carrier.set_substep_hook(nullptr);
      }
      res.trials[k] = runner.Run(opt.first_trial + k, record);
      res.trials[k].wall_time_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
    }
  }
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

std::string FailureKind(const std::string& failure) {
  // "penalty: F-t > delta-collision (21.8 N > 20 N)" -> "penalty: F-t > delta-collision".
  std::string out;
  bool in_paren = false;
  for (char ch : failure) {
    if (ch == '(') in_paren = true;
    if (!in_paren) out += ch;
    if (ch == ')') in_paren = false;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  for (size_t p; (p = out.find("  ")) != std::string::npos;) out.erase(p, 1);
  for (size_t p; (p = out.find(" ;")) != std::string::npos;) out.erase(p, 1);
  return out;
}

RunSummary Summarise(const RunResult& r) {
  RunSummary s;
  int ok = 0;
  for (const TrialOutcome& t : r.trials) {
    ok += t.success;
    s.sim_time_s += t.sim_time_s;
    s.trial_wall_time_s += t.wall_time_s;
    s.ik_tracking_solves += t.ik_tracking_solves;
    s.ik_global_resolves += t.ik_global_resolves;
    s.ik_unreachable += t.ik_unreachable;
    if (!t.success) ++s.failures[FailureKind(t.failure)];
  }
  s.success_rate = r.trials.empty() ? 0.0 : static_cast<double>(ok) / r.trials.size();
  return s;
}

std::vector<TaskSummary> SummariseTasks(const RunResult& r) {
  size_t n_tasks = 0;
  for (const TrialOutcome& t : r.trials) n_tasks = std::max(n_tasks, t.tasks.size());
  std::vector<TaskSummary> out(n_tasks);
  for (size_t i = 0; i < n_tasks; ++i) {
    TaskSummary& s = out[i];
    s.index = static_cast<int>(i);
    int nf = 0, nr = 0, nd = 0, nsc = 0, nset = 0;
    double force = 0, peak = 0, rmse2 = 0, settled2 = 0, dir = 0, scene = 0;
    for (const TrialOutcome& t : r.trials) {
      if (i >= t.tasks.size()) continue;
      const TaskOutcome& o = t.tasks[i];
      s.skill = o.skill;
      s.written = o.written;
      ++s.reached;
      s.succeeded += o.success;
      if (!o.success) ++s.failures[FailureKind(o.failure)];
      if (std::isfinite(o.mean_abs_force_n)) {
        force += o.mean_abs_force_n;
        peak = std::max(peak, o.peak_force_n);
        ++nf;
      }
      if (std::isfinite(o.force_rmse_n)) {
        rmse2 += o.force_rmse_n * o.force_rmse_n;
        ++nr;
      }
      if (std::isfinite(o.settled_rmse_n)) {
        settled2 += o.settled_rmse_n * o.settled_rmse_n;
        ++nset;
      }
      if (std::isfinite(o.final_dir_error_deg)) {
        dir += o.final_dir_error_deg;
        ++nd;
      }
      if (std::isfinite(o.scene_measure)) {
        scene += o.scene_measure;
        ++nsc;
      }
    }
    if (nf) {
      s.mean_abs_force_n = force / nf;
      s.max_peak_force_n = peak;
    }
    if (nr) s.force_rmse_n = std::sqrt(rmse2 / nr);
    if (nset) s.settled_rmse_n = std::sqrt(settled2 / nset);
    if (nd) s.final_dir_error_deg = dir / nd;
    if (nsc) s.scene_measure_mean = scene / nsc;
  }
  return out;
}

Json RunJson(const RunResult& r) {
  const RunSummary sum = Summarise(r);
  Json j;
  j["task_model"] = r.task_model;
  j["robot"] = r.robot;
  j["agents"] = r.agents;
  j["trials"] = static_cast<int64_t>(r.trials.size());
  j["seed"] = r.options.seed;  // uint64, written exactly
  j["success_rate"] = sum.success_rate;
  Json fails = Json::MakeObject();
  for (const auto& [k, v] : sum.failures) fails[k] = v;
  j["failures"] = fails;
  Json tasks = Json::MakeArray();
  for (const TaskSummary& s : SummariseTasks(r)) {
    Json tj;
    tj["index"] = s.index;
    tj["skill"] = s.skill;
    tj["written"] = s.written;
    tj["reached"] = s.reached;
    tj["success_rate"] = s.success_rate();
    Json w = Json::MakeObject();
    for (const auto& [k, v] : s.failures) w[k] = v;
    tj["failures"] = w;
    if (std::isfinite(s.mean_abs_force_n)) {
      tj["mean_abs_force_n"] = s.mean_abs_force_n;
      tj["max_peak_force_n"] = s.max_peak_force_n;
    }
    if (std::isfinite(s.force_rmse_n)) tj["force_rmse_n"] = s.force_rmse_n;
    if (std::isfinite(s.settled_rmse_n)) tj["settled_rmse_n"] = s.settled_rmse_n;
    if (std::isfinite(s.final_dir_error_deg)) tj["final_dir_error_deg"] = s.final_dir_error_deg;
    if (std::isfinite(s.scene_measure_mean)) tj["scene_measure_mean"] = s.scene_measure_mean;
    tasks.Push(tj);
  }
  j["tasks"] = tasks;
  Json ik;
  ik["tracking_solves"] = sum.ik_tracking_solves;
  ik["global_resolves"] = sum.ik_global_resolves;
  ik["unreachable"] = sum.ik_unreachable;
  j["ik"] = ik;
  j["sim_time_s"] = sum.sim_time_s;
  j["trial_wall_time_s"] = sum.trial_wall_time_s;
  j["real_time_factor"] = sum.real_time_factor();
  j["wall_time_s"] = r.wall_time_s;
  // Each failed trial: its index reproduces it (trial k from (seed, k)).
  Json failed = Json::MakeArray();
  for (const TrialOutcome& t : r.trials) {
    if (t.success) continue;
    Json f;
    f["trial"] = t.trial;
    f["task"] = t.failed_task;
    f["failure"] = t.failure;
    failed.Push(f);
  }
  j["failed_trials"] = failed;
  return j;
}

}  // namespace sa::executor

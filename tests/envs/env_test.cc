// Environment behaviour: randomisation ranges and statistics, determinism across thread counts,
// resumable VecEnv state, and the baselines' expected physics on a small episode set.
#include <gtest/gtest.h>

#include <cmath>

#include "common/rng.h"
#include "envs/baselines.h"
#include "envs/evaluate.h"
#include "envs/factory.h"
#include "envs/rv_rv.h"
#include "envs/scene.h"
#include "envs/vec_env.h"

namespace sa::envs {
namespace {

std::string Config(const char* name) { return std::string(SA_SOURCE_DIR) + "/configs/envs/" + name; }

// The observed direction is the true one tilted by the drawn error angle; error angles are
// uniform in [0, max].
TEST(Randomisation, ErrorAngleIsUniformUpToMaximum) {
  for (const char* name : {"pr_pr.yaml", "pc1_pc1.yaml"}) {
    EnvConfig cfg = LoadEnvConfig(Config(name));
    auto envs = MakeEnvs(cfg, 1);
    Env& env = *envs[0];
    env.set_record_trace(true);
    std::vector<double> obs(env.spec().obs_dim), act(env.spec().act_dim, 0.0);
    const int n = 400;
    double sum = 0, max_seen = 0;
    for (int k = 0; k < n; ++k) {
      env.Reset(EpisodeSeed(7, 0, k), obs.data());
      const Vec3 observed(obs[0], obs[1], obs[2]);
      env.Step(act.data(), obs.data());  // zero action keeps the estimate unchanged
      const StepTrace& s = env.trace().back();
      const Vec3 truth(s.dir_true[0], s.dir_true[1], s.dir_true[2]);
      const double err = env.Metrics().error_angle_deg;
      EXPECT_NEAR(AngleDeg(observed, truth), err, 1e-6) << name;
      sum += err;
      max_seen = std::max(max_seen, err);
    }
    const double max = cfg.common.max_error_deg;
    EXPECT_LE(max_seen, max);
    EXPECT_GT(max_seen, 0.95 * max);
    // Mean of U(0, max) is max/2 with sd max/sqrt(12 n).
    EXPECT_NEAR(sum / n, max / 2, 4 * max / std::sqrt(12.0 * n)) << name;
  }
}

// The door scene disables contacts (models/training/rv_rv.xml): no geom of it may collide, so
// the episodes are those of the same scene with contacts enabled, bit for bit.
TEST(RvRvScene, DisabledContactsLeaveEveryEpisodeAsItWas) {
  EnvConfig cfg = LoadEnvConfig(Config("rv_rv.yaml"));
  std::shared_ptr<mjModel> off = LoadModel(cfg.common.model_path);
  ASSERT_TRUE(off->opt.disableflags & mjDSBL_CONTACT);
  std::shared_ptr<mjModel> on = CopyModel(off.get());
  on->opt.disableflags &= ~mjDSBL_CONTACT;
  RvRvEnv env_a(cfg, off), env_b(cfg, on);
  Env &a = env_a, &b = env_b;  // the public interface
  std::vector<double> oa(a.spec().obs_dim), ob(b.spec().obs_dim), act(a.spec().act_dim, 0.0);
  int steps = 0;
  for (int k = 0; k < 3; ++k) {
    a.Reset(EpisodeSeed(3, 0, k), oa.data());
    b.Reset(EpisodeSeed(3, 0, k), ob.data());
    for (bool done = false; !done; ++steps) {
      act[0] = 0.3 * std::sin(0.1 * steps);  // some correction to the admittance, the same for both
      const StepResult ra = a.Step(act.data(), oa.data());
      const StepResult rb = b.Step(act.data(), ob.data());
      ASSERT_EQ(oa, ob) << "episode " << k << " step " << steps;
      ASSERT_EQ(ra.reward, rb.reward);
      done = ra.terminated || ra.truncated;
      ASSERT_EQ(done, rb.terminated || rb.truncated);
    }
    EXPECT_TRUE(a.Metrics().success) << "the admittance opens the door";
    EXPECT_EQ(a.Metrics().mean_abs_force_n, b.Metrics().mean_abs_force_n);
  }
  EXPECT_GT(steps, 150);
}

TEST(Randomisation, FixedErrorOverridesTheDraw) {
  EnvConfig cfg = LoadEnvConfig(Config("rv_rv.yaml"));
  cfg.common.fixed_error_deg = 7.5;
  auto envs = MakeEnvs(cfg, 1);
  std::vector<double> obs(envs[0]->spec().obs_dim);
  for (int k = 0; k < 5; ++k) {
    envs[0]->Reset(k, obs.data());
    EXPECT_DOUBLE_EQ(envs[0]->Metrics().error_angle_deg, 7.5);
  }
}

// RV-RV's hinge tilt: the demonstration shows a door hinged along +z, the true hinge is tilted
// by the drawn angle (any direction), so with no demonstration error the observed tangent misses
// the true one by at most the tilt, and by the tilt itself when the hinge leans along the radius.
TEST(Randomisation, HingeTiltTurnsTheTrueDoorOffTheDemonstratedOne) {
  EnvConfig cfg = LoadEnvConfig(Config("rv_rv.yaml"));
  cfg.common.fixed_error_deg = 0;
  cfg.rv_rv.hinge_tilt_deg = {12, 12};
  auto envs = MakeEnvs(cfg, 1);
  Env& env = *envs[0];
  env.set_record_trace(true);
  std::vector<double> obs(env.spec().obs_dim), act(env.spec().act_dim, 0.0);
  double max_seen = 0;
  for (int k = 0; k < 60; ++k) {
    env.Reset(EpisodeSeed(5, 0, k), obs.data());
    const Vec3 observed(obs[0], obs[1], obs[2]);
    EXPECT_NEAR(observed.z(), 0.0, 1e-12);  // the demonstrated door is upright
    env.Step(act.data(), obs.data());
    const StepTrace& s = env.trace().back();
    const double a = AngleDeg(observed, Vec3(s.dir_true[0], s.dir_true[1], s.dir_true[2]));
    EXPECT_LE(a, 12.0 + 0.5);
    max_seen = std::max(max_seen, a);
  }
  EXPECT_GT(max_seen, 10.0);
}

std::vector<double> RunVec(const std::string& cfg, int threads, int steps, VecEnvState* mid = nullptr,
                           int save_at = -1) {
  VecEnv vec(MakeEnvs(cfg, 4), threads);
  const int n = vec.size(), od = vec.spec().obs_dim, ad = vec.spec().act_dim;
  std::vector<double> obs(n * od), act(n * ad), rew(n), fin(n * od), out;
  std::vector<uint8_t> term(n), trunc(n);
  sa::Rng rng(3);
  vec.Reset(11, obs.data());
  for (int t = 0; t < steps; ++t) {
    if (t == save_at && mid) *mid = vec.SaveState();
    for (auto& a : act) a = rng.Uniform(-1, 1);
    vec.Step(act.data(), obs.data(), rew.data(), term.data(), trunc.data(), fin.data());
    out.insert(out.end(), obs.begin(), obs.end());
    out.insert(out.end(), rew.begin(), rew.end());
  }
  return out;
}

TEST(VecEnv, BitIdenticalForOneAndTwoThreads) {
  for (const char* name : {"pr_pr.yaml", "rv_rv.yaml", "pc1_pc1.yaml"}) {
    const auto a = RunVec(Config(name), 1, 90);
    const auto b = RunVec(Config(name), 2, 90);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double))) << name;
  }
}

TEST(VecEnv, RestoredStateContinuesExactly) {
  // PR-PR crosses an episode boundary (40 steps); PC1-PC1 (random actions end its episodes early)
  // also rebuilds its observation history (history_steps 2) by the replay.
  for (const char* name : {"pr_pr.yaml", "pc1_pc1.yaml"}) {
    const std::string cfg = Config(name);
    VecEnvState mid;
    const auto full = RunVec(cfg, 2, 60, &mid, 50);
    VecEnv vec(MakeEnvs(cfg, 4), 2);
    const int n = vec.size(), od = vec.spec().obs_dim, ad = vec.spec().act_dim;
    std::vector<double> obs(n * od), act(n * ad), rew(n), fin(n * od);
    std::vector<uint8_t> term(n), trunc(n);
    vec.RestoreState(mid, obs.data());
    sa::Rng rng(3);
    for (int t = 0; t < 50 * n * ad; ++t) rng.Uniform(-1, 1);  // the first 50 steps' draws
    const size_t row = n * od + n;
    for (int t = 50; t < 60; ++t) {
      for (auto& a : act) a = rng.Uniform(-1, 1);
      vec.Step(act.data(), obs.data(), rew.data(), term.data(), trunc.data(), fin.data());
      EXPECT_EQ(0, std::memcmp(obs.data(), full.data() + t * row, n * od * sizeof(double)))
          << name << " step " << t;
    }
  }
}

TEST(Evaluate, SameMetricsWhateverTheThreadCount) {
  EnvConfig cfg = LoadEnvConfig(Config("rv_rv.yaml"));
  auto ctrl = MakeBaseline("classical", cfg);
  EvalOptions o;
  o.episodes = 12;
  o.threads = 1;
  EvalResult a = Evaluate(cfg, *ctrl, o);
  o.threads = 2;
  EvalResult b = Evaluate(cfg, *ctrl, o);
  for (int k = 0; k < o.episodes; ++k) {
    EXPECT_EQ(a.episodes[k].mean_abs_force_n, b.episodes[k].mean_abs_force_n);
    EXPECT_EQ(a.episodes[k].steps, b.episodes[k].steps);
  }
}

// The expected physics: classical control succeeds, open loop mostly fails.
TEST(Baselines, ClassicalSucceedsWhereOpenLoopFails) {
  // Measured on these 40 episodes (seed 99), `skillagent eval --env configs/envs/<file>
  // --controller classical|open-loop --episodes 40 --seed 99 --json -`: the classical law's force
  // metric (mean |f|, or the wipe's normal-force RMSE) and open loop's. The law is held within
  // 1.25x of its figure (its gains are tuned: `classical.tuned` in each config); open loop must
  // stay far worse (64x and 60x the law's mean |f| on the drawer and the door, 8x the law's
  // RMSE on the wipe), so a scene that open loop could do would fail the ratio.
  struct Expected {
    const char* file;
    double classical_n, min_ratio;
  };
  for (const Expected e : {Expected{"pr_pr.yaml", 0.838, 20}, Expected{"rv_rv.yaml", 2.501, 20},
                           Expected{"pc1_pc1.yaml", 0.827, 4}}) {
    const char* name = e.file;
    EnvConfig cfg = LoadEnvConfig(Config(name));
    EvalOptions o;
    o.episodes = 40;
    o.threads = 2;
    o.seed = 99;
    EvalResult classical = Evaluate(cfg, *MakeBaseline("classical", cfg), o);
    EvalResult open = Evaluate(cfg, *MakeBaseline("open-loop", cfg), o);
    EXPECT_GE(classical.summary.success_rate, 0.95) << name;
    EXPECT_LE(open.summary.success_rate, 0.4) << name;
    // The wipe presses towards the target normal force either way: its measure is the error.
    const bool pc1 = cfg.common.skill == skills::ContactSkill::kPc1Pc1;
    const double law = pc1 ? classical.summary.force_rmse_n : classical.summary.mean_abs_force_n;
    const double loop = pc1 ? open.summary.force_rmse_n : open.summary.mean_abs_force_n;
    EXPECT_LT(law, 1.25 * e.classical_n) << name;
    EXPECT_GT(loop, e.min_ratio * law) << name;
  }
}

// In a residual env (action.residual: classical) the baselines act as corrections to the
// classical law the agent adds (through the wipe's correction dead zone): every baseline gives the
// plain env's episodes (to rounding), and a zero correction is the classical law, not open loop.
TEST(Baselines, AreTheSameLawsInAResidualEnv) {
  struct Zero : policies::Controller {
    explicit Zero(int n) : n(n) {}
    int n;
    std::string name() const override { return "zero"; }
    void Act(const double*, double* action) override { std::fill(action, action + n, 0.0); }
    std::unique_ptr<policies::Controller> Clone() const override {
      return std::make_unique<Zero>(n);
    }
  };
  for (const char* file : {"pc1_pc1.yaml", "pr_pr.yaml", "rv_rv.yaml"}) {
    EnvConfig plain = LoadEnvConfig(Config(file));
    plain.common.residual_on_classical = false;
    EnvConfig residual = plain;
    residual.common.residual_on_classical = true;
    const bool pc1 = plain.common.skill == skills::ContactSkill::kPc1Pc1;
    if (pc1) residual.pc1.correction_dead_zone = 0.15;  // the baselines act through it too
    EvalOptions o;
    o.episodes = pc1 ? 12 : 6;
    o.threads = 2;
    o.seed = 7;
    // Equal up to rounding: the correction and its dead zone's inverse are a few more roundings of
    // the same d_n (1e-12 N is far below any difference between laws).
    constexpr double kRounding = 1e-12;
    auto same = [&](const EvalResult& a, const EvalResult& b, const std::string& what) {
      ASSERT_EQ(a.episodes.size(), b.episodes.size());
      for (size_t i = 0; i < a.episodes.size(); ++i) {
        if (pc1) {  // the direction skills have no force target: their RMSE is NaN
          EXPECT_NEAR(a.episodes[i].force_rmse_n, b.episodes[i].force_rmse_n, kRounding)
              << what << i;
        }
        EXPECT_NEAR(a.episodes[i].mean_abs_force_n, b.episodes[i].mean_abs_force_n, kRounding)
            << what << i;
        EXPECT_EQ(a.episodes[i].success, b.episodes[i].success) << what << i;
      }
    };
    std::vector<std::string> names = {"classical", "open-loop"};
    if (!pc1) names.push_back("direction-only");
    for (const std::string& name : names)
      same(Evaluate(plain, *MakeBaseline(name, plain), o),
           Evaluate(residual, *MakeBaseline(name, residual), o), std::string(file) + " " + name);
    const int act_dim = pc1 ? 1 : 6;
    same(Evaluate(plain, *MakeBaseline("classical", plain), o),
         Evaluate(residual, Zero(act_dim), o), std::string(file) + " zero");
    // ... and the open-loop episodes differ from the classical ones (the test can fail).
    EXPECT_NE(Evaluate(plain, *MakeBaseline("open-loop", plain), o).summary.mean_abs_force_n,
              Evaluate(residual, Zero(act_dim), o).summary.mean_abs_force_n) << file;
  }
}

// Penalties come from the episode's forces: the direction-only law on PR-PR overshoots and
// reports F-t/F-u > delta-collision as its reason.
TEST(Baselines, DirectionOnlyFailuresNameThePenalty) {
  EnvConfig cfg = LoadEnvConfig(Config("pr_pr.yaml"));
  cfg.common.fixed_error_deg = 15;
  EvalOptions o;
  o.episodes = 10;
  EvalResult r = Evaluate(cfg, *MakeBaseline("direction-only", cfg), o);
  int named = 0;
  for (const auto& e : r.episodes)
    if (!e.success) named += e.failure.find("delta-collision") != std::string::npos;
  EXPECT_GT(named, 0);
  EXPECT_LT(r.summary.success_rate, 0.9);
}

}  // namespace
}  // namespace sa::envs

namespace sa::envs {
namespace {

// Terminal variants (paper section 4.3) reuse the skill's env with another skill's termination
// from the library: the episode ends at that skill's reward condition.
TEST(TerminalVariants, EndAtTheirOwnConditions) {
  struct Case {
    const char* config;
    const char* termination;
  };
  for (const Case& c : {Case{"pr_pr.yaml", "OP-PR"}, Case{"pr_pr.yaml", "PR-OP"},
                        Case{"rv_rv.yaml", "OR-RV"}, Case{"rv_rv.yaml", "RV-OR"}}) {
    EnvConfig cfg = LoadEnvConfig(Config(c.config), c.termination);
    EXPECT_EQ(cfg.common.termination, c.termination);
    EXPECT_DOUBLE_EQ(cfg.common.delta_zero_n, cfg.common.variant_delta_zero_n);
    EvalOptions o;
    o.episodes = 12;
    o.threads = 2;
    EvalResult r = Evaluate(cfg, *MakeBaseline("classical", cfg), o);
    EXPECT_GE(r.summary.success_rate, 0.9) << c.termination;
    // They stop at their condition, before the time-out.
    EXPECT_LT(r.summary.mean_steps, cfg.common.max_steps) << c.termination;
  }
  // The drawer-close stops at the end stop: the force along the motion exceeds delta-zero there.
  EnvConfig cfg = LoadEnvConfig(Config("pr_pr.yaml"), "PR-OP");
  auto envs = MakeEnvs(cfg, 1);
  envs[0]->set_record_trace(true);
  std::vector<double> obs(envs[0]->spec().obs_dim), act(envs[0]->spec().act_dim);
  auto ctrl = MakeBaseline("classical", cfg);
  envs[0]->Reset(5, obs.data());
  StepResult s;
  do {
    ctrl->Act(obs.data(), act.data());
    s = envs[0]->Step(act.data(), obs.data());
  } while (!s.terminated && !s.truncated);
  EXPECT_TRUE(s.terminated && s.success);
  const StepTrace& last = envs[0]->trace().back();
  const Vec3 f(last.f_world[0], last.f_world[1], last.f_world[2]);
  const Vec3 axis(last.dir_true[0], last.dir_true[1], last.dir_true[2]);
  EXPECT_GT(-f.dot(axis), cfg.common.delta_zero_n);
}

TEST(TerminalVariants, UnknownVariantIsAnInputError) {
  EXPECT_THROW(LoadEnvConfig(Config("pr_pr.yaml"), "OR-RV"), InputError);
}

// observation.history_steps appends the previous (observation, clipped action) pairs, newest
// first, starting from the first observation at rest; the scene itself is unchanged by it.
TEST(History, AppendsPreviousObservationsAndActionsNewestFirst) {
  EnvConfig plain = LoadEnvConfig(Config("pc1_pc1.yaml"));
  plain.common.history_steps = 0;
  plain.common.error_integral = false;  // the paper's 10 values (err_sum: tests/envs/robustness)
  plain.common.normal_error = false;
  EnvConfig stacked = plain;
  stacked.common.history_steps = 2;
  auto a = MakeEnvs(plain, 1), b = MakeEnvs(stacked, 1);
  const int d = a[0]->spec().obs_dim;
  ASSERT_EQ(d, 10);
  ASSERT_EQ(b[0]->spec().obs_dim, 10 + 2 * 11);
  EXPECT_EQ(b[0]->spec().obs_names[10], "prev1_n_x");
  EXPECT_EQ(b[0]->spec().obs_names[20], "prev1_d_n");
  EXPECT_EQ(b[0]->spec().obs_names[31], "prev2_d_n");
  std::vector<double> oa(d), ob(b[0]->spec().obs_dim);
  a[0]->Reset(99, oa.data());
  b[0]->Reset(99, ob.data());
  for (int i = 0; i < d; ++i) {
    EXPECT_EQ(ob[i], oa[i]);
    EXPECT_EQ(ob[10 + i], oa[i]);
    EXPECT_EQ(ob[21 + i], oa[i]);
  }
  EXPECT_EQ(ob[20], 0.0);
  EXPECT_EQ(ob[31], 0.0);
  const double actions[3] = {3.0, -0.25, 0.5};  // the first is clipped to 1
  std::vector<std::vector<double>> seen = {oa};
  for (double u : actions) {
    a[0]->Step(&u, oa.data());
    b[0]->Step(&u, ob.data());
    seen.push_back(oa);
  }
  for (int i = 0; i < d; ++i) {
    EXPECT_EQ(ob[i], seen[3][i]);
    EXPECT_EQ(ob[10 + i], seen[2][i]);
    EXPECT_EQ(ob[21 + i], seen[1][i]);
  }
  EXPECT_EQ(ob[20], 0.5);
  EXPECT_EQ(ob[31], -0.25);
  EXPECT_EQ(a[0]->Metrics().force_rmse_n, b[0]->Metrics().force_rmse_n);
}

TEST(History, OutOfRangeIsAnInputError) {
  const std::string text = "skill: PC1-PC1\nmodel: ../../models/training/pc1_pc1.xml\n"
                           "observation:\n  history_steps: 9\n";
  try {
    ParseEnvConfig(text, Config("inline.yaml"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("history_steps"), std::string::npos) << e.what();
  }
}

// Paper section 4.3: the wipe controls F-u to f_c. The printed f_desk = floor(|df| / f_step)
// also counts df's tangential part (the sliding friction along the wipe and the observed normal's
// error, about 1.4 N of friction in these episodes), so under reward_force_error "paper" a
// controller that holds F-u at f_c still loses reward (0.3 units a step here: its optimum is off
// f_c), while the default measures F-u - f_c alone and loses none. Same episodes, same actions.
TEST(Pc1Reward, PrintedForceErrorPenalisesHoldingTheTargetNormalForce) {
  EnvConfig normal = LoadEnvConfig(Config("pc1_pc1.yaml"));
  normal.common.history_steps = 0;
  normal.common.error_integral = false;  // the paper's 10 observation values
  normal.common.normal_error = false;
  normal.pc1.reward_force_error = "normal_floor";
  EnvConfig paper = normal;
  paper.pc1.reward_force_error = "paper";
  auto a = MakeEnvs(normal, 1), b = MakeEnvs(paper, 1);
  auto pi = MakeBaseline("classical", normal);
  ASSERT_EQ(a[0]->spec().obs_dim, 10);
  std::vector<double> oa(10), ob(10);
  int steady_steps = 0;
  double loss_normal = 0, loss_paper = 0;  // f_max/2 - reward, summed over steady steps
  for (int k = 0; k < 10; ++k) {
    a[0]->Reset(EpisodeSeed(5, 0, k), oa.data());
    b[0]->Reset(EpisodeSeed(5, 0, k), ob.data());
    pi->Reset();
    for (int t = 0; t < normal.common.max_steps - 1; ++t) {
      double u;
      pi->Act(oa.data(), &u);
      const StepResult ra = a[0]->Step(&u, oa.data());
      const StepResult rb = b[0]->Step(&u, ob.data());
      ASSERT_EQ(oa, ob);  // the reward definition does not touch the physics
      if (t < 40) continue;  // past the PI's transient: F-u within a step of f_c
      ++steady_steps;
      loss_normal += normal.pc1.f_max / 2.0 - ra.reward;
      loss_paper += normal.pc1.f_max / 2.0 - rb.reward;
    }
  }
  ASSERT_GT(steady_steps, 300);
  EXPECT_LT(loss_normal / steady_steps, 0.02);
  EXPECT_GT(loss_paper / steady_steps, 0.15);
}

// The safety stop ends a PR-PR / RV-RV episode as a truncation (the trainer bootstraps from the
// stopped state's value), not a termination, so ending an episode there never pays; it fails.
TEST(SafetyStop, TruncatesTheEpisodeAndFails) {
  EnvConfig cfg = LoadEnvConfig(Config("rv_rv.yaml"));
  cfg.common.safety_stop_n = 60;  // the open-loop door (straight tangent) passes 60 N
  auto envs = MakeEnvs(cfg, 1);
  std::vector<double> obs(envs[0]->spec().obs_dim), act(envs[0]->spec().act_dim, 0.0);
  envs[0]->Reset(EpisodeSeed(3, 0, 0), obs.data());
  // Open loop in either action form (in the residual env a zero action is the admittance).
  const auto open_loop = MakeBaseline("open-loop", cfg);
  StepResult r;
  int t = 0;
  do {
    open_loop->Act(obs.data(), act.data());
    r = envs[0]->Step(act.data(), obs.data());
    ++t;
  } while (!r.terminated && !r.truncated);
  EXPECT_LT(t, cfg.common.max_steps);  // before the time-out
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_FALSE(r.success);
  EXPECT_LT(r.reward, -60.0);  // the step's own -|f|
  EXPECT_FALSE(envs[0]->Metrics().success);
}

}  // namespace
}  // namespace sa::envs

#include "ppo/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numeric>

#include "ppo/evaluate.h"
#include "ppo/gae.h"
#include "policies/policy_controller.h"

namespace sa::ppo {

namespace {
constexpr double kHalfLog2Pi = 0.91893853320467274178;
double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
bool AllFinite(const double* x, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}
// Appends/reads raw values to/from a byte string (the per-rank pieces of a checkpoint's env state).
template <typename T>
void PutRaw(std::string* out, const T* x, size_t n) {
  out->append(reinterpret_cast<const char*>(x), sizeof(T) * n);
}
template <typename T>
void GetRaw(const std::string& in, size_t* at, T* x, size_t n) {
  if (*at + sizeof(T) * n > in.size()) throw JobFailed("a rank's env state is short");
  if (n == 0) return;  // x may be an empty vector's null data(): memcpy must not see it
  std::memcpy(x, in.data() + *at, sizeof(T) * n);
  *at += sizeof(T) * n;
}
// An episode's metrics as numbers (for the exchange of evaluation episodes between ranks; the
// failure text stays on the rank that ran it).
constexpr int kMetricLen = 10;
void PackMetrics(const envs::EpisodeMetrics& m, double* x) {
  const double v[kMetricLen] = {double(m.success),     double(m.steps),
                                m.episode_return,       m.mean_abs_force_n,
                                m.peak_force_n,         m.error_angle_deg,
                                m.final_dir_error_deg,  m.force_rmse_n,
                                double(m.detached),     double(m.overforce)};
  std::copy(v, v + kMetricLen, x);
}
envs::EpisodeMetrics UnpackMetrics(const double* x) {
  envs::EpisodeMetrics m;
  m.success = x[0] != 0;
  m.steps = static_cast<int>(x[1]);
  m.episode_return = x[2];
  m.mean_abs_force_n = x[3];
  m.peak_force_n = x[4];
  m.error_angle_deg = x[5];
  m.final_dir_error_deg = x[6];
  m.force_rmse_n = x[7];
  m.detached = x[8] != 0;
  m.overforce = x[9] != 0;
  return m;
}
std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "\n" : "") + v[i];
  return s;
}
}  // namespace

Trainer::Trainer(TrainConfig cfg, EnvFactory make_envs, int threads, Dist* dist)
    : cfg_(std::move(cfg)),
      make_envs_(std::move(make_envs)),
      threads_(std::max(1, threads)),
      dist_(dist ? dist : &SingleProcess()) {
  if (cfg_.n_envs < dist_->size())
    throw InputError((cfg_.file.empty() ? std::string("train config") : cfg_.file) +
                     ": n_envs (" + std::to_string(cfg_.n_envs) + ") is less than the " +
                     std::to_string(dist_->size()) + " ranks; every rank steps at least one env");
  local_ = BlockOf(cfg_.n_envs, dist_->rank(), dist_->size());
  vec_ = std::make_unique<envs::VecEnv>(make_envs_(local_.size()), threads_, local_.lo);
  const envs::EnvSpec& sp = vec_->spec();
  NetShape shape;
  shape.obs_dim = sp.obs_dim;
  shape.act_dim = sp.act_dim;
  shape.hidden = cfg_.hidden;
  layout_ = ParamLayout(shape);
  learner_ =
      std::make_unique<Learner>(layout_, cfg_.batch_size, cfg_.grad_shards, threads_, dist_,
                                cfg_.learner_precision == "float32" ? LearnerPrecision::kFloat32
                                                                    : LearnerPrecision::kFloat64);
  params_ = Eigen::VectorXd::Zero(layout_.size);
  grad_ = Eigen::VectorXd::Zero(layout_.size);
  adam_.eps = cfg_.adam_eps;
  adam_.Init(layout_.size);
  const int E = cfg_.n_envs, od = sp.obs_dim, ad = sp.act_dim;
  const size_t N = size_t(cfg_.n_steps) * E;
  obs_raw_.resize(size_t(E) * od);
  obs_n_.resize(size_t(E) * od);
  final_obs_.resize(size_t(E) * od);
  final_n_.resize(od);
  step_rew_.resize(E);
  act_flat_.resize(size_t(E) * ad);
  term_.resize(E);
  trunc_.resize(E);
  b_obs_.resize(N * od);
  b_act_.resize(N * ad);
  b_logp_.resize(N);
  b_val_.resize(N);
  b_rew_.resize(N);
  b_adv_.resize(N);
  b_ret_.resize(N);
  b_done_.resize(N);
  last_val_.resize(E);
  perm_.resize(N);
  ws_actor_.resize(E);
  ws_critic_.resize(E);
  const int L = local_.size();
  loc_obs_.resize(size_t(L) * od);
  loc_final_.resize(size_t(L) * od);
  loc_rew_.resize(L);
  loc_term_.resize(L);
  loc_trunc_.resize(L);
  rec_local_.resize(size_t(L) * (ad + 2 * od + 9));
  rec_all_.resize(size_t(E) * (ad + 2 * od + 9));
  norm_.enabled = cfg_.norm_obs;
  norm_.clip = cfg_.clip_obs;
  norm_.epsilon = cfg_.norm_epsilon;
}

void Trainer::Normalize(const double* raw, double* out) const { norm_.Apply(raw, out); }

void Trainer::RefreshActingNets() {
  ToMlp(layout_, params_.data(), true, &actor_);
  ToMlp(layout_, params_.data(), false, &critic_);
  for (auto& w : ws_actor_) w.Resize(actor_);
  for (auto& w : ws_critic_) w.Resize(critic_);
}

void Trainer::Start() {
  const int E = cfg_.n_envs, od = spec().obs_dim;
  Rng init_rng(envs::EpisodeSeed(cfg_.seed, ~0ULL, 1));
  InitParams(layout_, cfg_.log_std_init, init_rng, params_.data());
  adam_.Init(layout_.size);
  obs_rms_.Init(od);
  ret_rms_.Init(1);
  ret_ = Eigen::VectorXd::Zero(E);
  env_rng_.clear();
  for (int e = 0; e < E; ++e) env_rng_.emplace_back(envs::EpisodeSeed(cfg_.seed, e, ~0ULL));
  learner_rng_.Seed(envs::EpisodeSeed(cfg_.seed, ~0ULL, 2));
  steps_ = iterations_ = n_updates_ = 0;
  ep_info_.clear();
  vec_->Reset(cfg_.seed, loc_obs_.data());
  dist_->AllgatherItems(loc_obs_.data(), E, od, obs_raw_.data());
  if (!AllFinite(obs_raw_.data(), obs_raw_.size()))
    throw Diverged("non-finite observation after reset");
  if (cfg_.norm_obs) obs_rms_.Update(obs_raw_.data(), E);
  norm_.mean = obs_rms_.mean;
  norm_.var = obs_rms_.var;
  for (int e = 0; e < E; ++e) Normalize(&obs_raw_[size_t(e) * od], &obs_n_[size_t(e) * od]);
  RefreshActingNets();
}

// After a step: every rank sends its envs' records, and every rank receives all of them in env
// order (the acting results for the rollout buffer; the step's observations, rewards and flags;
// the finished episodes), so what follows (statistics, normalisation, reward scaling, GAE) runs
// over all envs on every rank with the single-process arithmetic.
void Trainer::ExchangeStep(size_t base) {
  const int E = cfg_.n_envs, od = spec().obs_dim, ad = spec().act_dim;
  const int R = ad + 2 * od + 9;
  size_t next_finished = 0;
  for (int j = 0; j < local_.size(); ++j) {
    const int e = local_.lo + j;
    const size_t i = base + e;
    double* r = &rec_local_[size_t(j) * R];
    std::copy(&b_act_[i * ad], &b_act_[i * ad] + ad, r);
    r[ad] = b_logp_[i];
    r[ad + 1] = b_val_[i];
    std::copy(&loc_obs_[size_t(j) * od], &loc_obs_[size_t(j) * od] + od, r + ad + 2);
    std::copy(&loc_final_[size_t(j) * od], &loc_final_[size_t(j) * od] + od, r + ad + 2 + od);
    double* f = r + ad + 2 + 2 * od;
    f[0] = loc_rew_[j];
    f[1] = loc_term_[j];
    f[2] = loc_trunc_[j];
    const bool done = loc_term_[j] || loc_trunc_[j];  // VecEnv listed it in finished_, in order
    f[3] = done;
    const envs::EpisodeMetrics m = done ? finished_.at(next_finished++) : envs::EpisodeMetrics();
    f[4] = m.episode_return;
    f[5] = m.steps;
    f[6] = m.success;
  }
  const double t0 = Now();
  dist_->AllgatherItems(rec_local_.data(), E, R, rec_all_.data());
  comm_s_ += Now() - t0;
  finished_all_.clear();
  for (int e = 0; e < E; ++e) {
    const size_t i = base + e;
    const double* r = &rec_all_[size_t(e) * R];
    std::copy(r, r + ad, &b_act_[i * ad]);
    b_logp_[i] = r[ad];
    b_val_[i] = r[ad + 1];
    std::copy(r + ad + 2, r + ad + 2 + od, &obs_raw_[size_t(e) * od]);
    std::copy(r + ad + 2 + od, r + ad + 2 + 2 * od, &final_obs_[size_t(e) * od]);
    const double* f = r + ad + 2 + 2 * od;
    step_rew_[e] = f[0];
    term_[e] = f[1] != 0;
    trunc_[e] = f[2] != 0;
    if (f[3] != 0) {
      envs::EpisodeMetrics m;
      m.episode_return = f[4];
      m.steps = static_cast<int>(f[5]);
      m.success = f[6] != 0;
      finished_all_.push_back(m);
    }
  }
}

void Trainer::CollectRollout(IterationStats* st) {
  const int E = cfg_.n_envs, od = spec().obs_dim, ad = spec().act_dim;
  const double* log_std = params_.data() + layout_.log_std;
  double sum_log_std = 0;
  for (int k = 0; k < ad; ++k) sum_log_std += log_std[k];
  for (int t = 0; t < cfg_.n_steps; ++t) {
    const size_t base = size_t(t) * E;
    for (int e = 0; e < E; ++e) {
      const double* o = &obs_n_[size_t(e) * od];
      std::copy(o, o + od, &b_obs_[(base + e) * od]);
    }
    // Act (this rank's envs): Gaussian sample around the actor's mean (policies::MlpForward, as
    // the runtime), from the env's own generator.
#ifdef SA_HAVE_OPENMP
#pragma omp parallel for num_threads(threads_) schedule(static) if (threads_ > 1 && local_.size() > 1)
#endif
    for (int e = local_.lo; e < local_.hi; ++e) {
      const size_t i = base + e;
      const double* o = &obs_n_[size_t(e) * od];
      double* a = &b_act_[i * ad];
      policies::MlpForward(actor_, o, ws_actor_[e], a);
      double zz = 0;
      for (int k = 0; k < ad; ++k) {
        const double mu = a[k];
        a[k] = mu + std::exp(log_std[k]) * env_rng_[e].Normal();
        const double z = (a[k] - mu) * std::exp(-log_std[k]);
        zz += z * z;
        act_flat_[size_t(e) * ad + k] = a[k];
      }
      b_logp_[i] = -0.5 * zz - sum_log_std - ad * kHalfLog2Pi;
      policies::MlpForward(critic_, o, ws_critic_[e], &b_val_[i]);
    }
    vec_->Step(&act_flat_[size_t(local_.lo) * ad], loc_obs_.data(), loc_rew_.data(),
               loc_term_.data(), loc_trunc_.data(), loc_final_.data(), &finished_);
    ExchangeStep(base);
    steps_ += E;
    if (!AllFinite(obs_raw_.data(), obs_raw_.size()) ||
        !AllFinite(final_obs_.data(), final_obs_.size()))
      throw Diverged("non-finite observation from the environment at step " +
                     std::to_string(steps_));
    if (!AllFinite(step_rew_.data(), step_rew_.size()))
      throw Diverged("non-finite reward from the environment at step " + std::to_string(steps_));
    for (const auto& m : finished_all_) {
      ep_info_.push_back({m.episode_return, double(m.steps), m.success ? 1.0 : 0.0});
      if (ep_info_.size() > 100) ep_info_.pop_front();
    }
    // VecNormalize: update the observation statistics, then normalise (also the final obs).
    if (cfg_.norm_obs) {
      obs_rms_.Update(obs_raw_.data(), E);
      norm_.mean = obs_rms_.mean;
      norm_.var = obs_rms_.var;
    }
    for (int e = 0; e < E; ++e) Normalize(&obs_raw_[size_t(e) * od], &obs_n_[size_t(e) * od]);
    // Return-based reward scaling.
    if (cfg_.norm_reward) {
      for (int e = 0; e < E; ++e) ret_[e] = ret_[e] * cfg_.gamma + step_rew_[e];
      ret_rms_.Update(ret_.data(), E);
      const double scale = std::sqrt(ret_rms_.var[0] + cfg_.norm_epsilon);
      for (int e = 0; e < E; ++e)
        step_rew_[e] = std::clamp(step_rew_[e] / scale, -cfg_.clip_reward, cfg_.clip_reward);
    }
    for (int e = 0; e < E; ++e) {
      const size_t i = base + e;
      const bool done = term_[e] || trunc_[e];
      if (done) ret_[e] = 0;
      double r = step_rew_[e];
      // A time-out is not a terminal state: bootstrap from the final observation's value.
      if (trunc_[e] && !term_[e]) {
        Normalize(&final_obs_[size_t(e) * od], final_n_.data());
        double v;
        policies::MlpForward(critic_, final_n_.data(), ws_critic_[e], &v);
        r += cfg_.gamma * v;
      }
      b_rew_[i] = r;
      b_done_[i] = done;
    }
  }
  for (int e = 0; e < E; ++e)
    policies::MlpForward(critic_, &obs_n_[size_t(e) * od], ws_critic_[e], &last_val_[e]);
  ComputeGae(cfg_.n_steps, E, b_rew_.data(), b_val_.data(), b_done_.data(), last_val_.data(),
             cfg_.gamma, cfg_.gae_lambda, b_adv_.data(), b_ret_.data());
  (void)st;
}

void Trainer::Update(IterationStats* st) {
  const int N = cfg_.n_steps * cfg_.n_envs;
  const double progress_remaining = 1.0 - double(steps_ - int64_t(N)) / double(cfg_.total_steps);
  const double lr = cfg_.lr_schedule == "linear"
                        ? cfg_.learning_rate * std::max(0.0, progress_remaining)
                        : cfg_.learning_rate;
  // The annealed exploration cap (policy.log_std_schedule: linear), by the same progress as lr.
  const double log_std_cap =
      cfg_.log_std_final +
      (cfg_.log_std_init - cfg_.log_std_final) * std::clamp(progress_remaining, 0.0, 1.0);
  LossConfig lc;
  lc.clip_range = cfg_.clip_range;
  lc.ent_coef = cfg_.ent_coef;
  lc.vf_coef = cfg_.vf_coef;
  lc.normalize_advantage = cfg_.normalize_advantage;
  RolloutView view{N, b_obs_.data(), b_act_.data(), b_logp_.data(), b_adv_.data(), b_ret_.data()};
  double pg = 0, vl = 0, ent = 0, kl = 0, cf = 0, last_loss = 0;
  int64_t batches = 0, samples = 0;
  bool stop = false;
  for (int epoch = 0; epoch < cfg_.n_epochs && !stop; ++epoch) {
    std::iota(perm_.begin(), perm_.end(), 0);
    for (int i = N - 1; i > 0; --i)
      std::swap(perm_[i], perm_[learner_rng_.Below(uint64_t(i) + 1)]);
    for (int lo = 0; lo < N; lo += cfg_.batch_size) {
      const int n = std::min(cfg_.batch_size, N - lo);
      if (n < 2) continue;
      LossStats s = learner_->LossAndGradient(params_.data(), view, perm_.data() + lo, n, lc,
                                              grad_.data());
      samples += n;
      if (!std::isfinite(s.loss) || !grad_.allFinite())
        throw Diverged("non-finite loss or gradient in the update of iteration " +
                       std::to_string(iterations_ + 1));
      pg += s.pg_loss;
      vl += s.value_loss;
      ent += -s.entropy;
      kl += s.approx_kl;
      cf += s.clip_fraction;
      last_loss = s.loss;
      ++batches;
      if (cfg_.target_kl > 0 && s.approx_kl > 1.5 * cfg_.target_kl) {
        stop = true;
        st->kl_stopped = true;
        break;
      }
      ClipGradNorm(grad_.data(), layout_.size, cfg_.max_grad_norm);
      adam_.Step(lr, grad_.data(), params_.data());
      if (cfg_.log_std_schedule == "linear") {
        for (int k = 0; k < spec().act_dim; ++k)
          params_[layout_.log_std + k] = std::min(params_[layout_.log_std + k], log_std_cap);
      }
    }
    ++n_updates_;
  }
  if (!params_.allFinite())
    throw Diverged("non-finite weights after the update of iteration " +
                   std::to_string(iterations_ + 1));
  RefreshActingNets();
  const double nb = std::max<int64_t>(1, batches);
  st->pg_loss = pg / nb;
  st->value_loss = vl / nb;
  st->entropy_loss = ent / nb;
  st->approx_kl = kl / nb;
  st->clip_fraction = cf / nb;
  st->loss = last_loss;
  st->learning_rate = lr;
  st->clip_range = cfg_.clip_range;
  st->n_updates = n_updates_;
  st->sample_epochs = samples;
  double sd = 0;
  for (int k = 0; k < spec().act_dim; ++k) sd += std::exp(params_[layout_.log_std + k]);
  st->std = sd / spec().act_dim;
  // Explained variance of the rollout values for the returns.
  double mr = 0, md = 0;
  for (int i = 0; i < N; ++i) {
    mr += b_ret_[i];
    md += b_ret_[i] - b_val_[i];
  }
  mr /= N;
  md /= N;
  double vr = 0, vd = 0;
  for (int i = 0; i < N; ++i) {
    vr += (b_ret_[i] - mr) * (b_ret_[i] - mr);
    const double d = b_ret_[i] - b_val_[i] - md;
    vd += d * d;
  }
  st->explained_variance = vr == 0 ? std::nan("") : 1.0 - vd / vr;
}

IterationStats Trainer::Iterate() {
  IterationStats st;
  const double comm0 = comm_s_ + learner_->comm_seconds();
  const double t0 = Now();
  CollectRollout(&st);
  const double t1 = Now();
  Update(&st);
  const double t2 = Now();
  ++iterations_;
  st.rollout_s = t1 - t0;
  st.learn_s = t2 - t1;
  st.comm_s = comm_s_ + learner_->comm_seconds() - comm0;
  st.steps = steps_;
  st.iterations = iterations_;
  if (ep_info_.empty()) {
    st.ep_rew_mean = st.ep_len_mean = st.success_rate = std::nan("");
  } else {
    double r = 0, l = 0, s = 0;
    for (const auto& e : ep_info_) {
      r += e.ret;
      l += e.len;
      s += e.success;
    }
    st.ep_rew_mean = r / ep_info_.size();
    st.ep_len_mean = l / ep_info_.size();
    st.success_rate = s / ep_info_.size();
  }
  return st;
}

CheckpointData Trainer::Save(const std::string& kind) const {
  CheckpointData d;
  const envs::EnvSpec& sp = spec();
  d.PutString("meta/skill", sp.name);
  d.PutU64("meta/obs_dim", sp.obs_dim);
  d.PutU64("meta/act_dim", sp.act_dim);
  d.PutString("meta/obs_names", Join(sp.obs_names));
  d.PutString("meta/act_names", Join(sp.act_names));
  d.Put("meta/hidden", std::vector<uint64_t>(cfg_.hidden.begin(), cfg_.hidden.end()));
  d.PutString("meta/activation", "tanh");
  d.PutString("meta/train_config", train_yaml_.empty() ? cfg_.ToYaml() : train_yaml_);
  d.PutString("meta/env_config", env_yaml_);
  d.PutU64("meta/seed", cfg_.seed);
  d.PutString("meta/version", version_);
  d.PutString("meta/kind", kind);
  auto vec = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  d.Put("model/params", vec(params_));
  d.Put("adam/m", vec(adam_.m));
  d.Put("adam/v", vec(adam_.v));
  d.PutU64("adam/t", uint64_t(adam_.t));
  d.PutU64("norm/obs_enabled", cfg_.norm_obs);
  d.Put("norm/obs_mean", vec(obs_rms_.mean));
  d.Put("norm/obs_var", vec(obs_rms_.var));
  d.PutF64("norm/obs_count", obs_rms_.count);
  d.PutF64("norm/clip_obs", cfg_.clip_obs);
  d.PutF64("norm/epsilon", cfg_.norm_epsilon);
  d.Put("norm/ret_mean", vec(ret_rms_.mean));
  d.Put("norm/ret_var", vec(ret_rms_.var));
  d.PutF64("norm/ret_count", ret_rms_.count);
  d.Put("norm/ret", vec(ret_));
  // Each env's generator and episode state live on the rank that steps it: gathered in env order.
  std::vector<uint64_t> rs, episodes, lens;
  std::vector<double> acts;
  for (const std::string& piece : dist_->AllgatherStrings(LocalEnvState())) {
    size_t at = 0;
    uint64_t n = 0;
    GetRaw(piece, &at, &n, 1);
    for (uint64_t j = 0; j < n; ++j) {
      uint64_t st[4], ep, len;
      GetRaw(piece, &at, st, 4);
      GetRaw(piece, &at, &ep, 1);
      GetRaw(piece, &at, &len, 1);
      rs.insert(rs.end(), st, st + 4);
      episodes.push_back(ep);
      lens.push_back(len);
      const size_t a0 = acts.size();
      acts.resize(a0 + len);
      GetRaw(piece, &at, acts.data() + a0, len);
    }
  }
  d.Put("rng/env", rs);
  d.Put("rng/learner", std::vector<uint64_t>(learner_rng_.state(), learner_rng_.state() + 4));
  d.PutU64("venv/seed", vec_->SaveState().seed);
  d.Put("venv/episode", episodes);
  d.Put("venv/action_lens", lens);
  d.Put("venv/actions", acts);
  d.Put("state/obs_raw", obs_raw_);
  d.PutU64("state/steps", uint64_t(steps_));
  d.PutU64("state/iterations", uint64_t(iterations_));
  d.PutU64("state/n_updates", uint64_t(n_updates_));
  std::vector<double> er, el, es;
  for (const auto& e : ep_info_) {
    er.push_back(e.ret);
    el.push_back(e.len);
    es.push_back(e.success);
  }
  d.Put("ep/returns", er);
  d.Put("ep/lengths", el);
  d.Put("ep/success", es);
  return d;
}

// This rank's envs: count, then per env its generator (4 words), episode counter and the current
// episode's actions (what Save needs from every rank).
std::string Trainer::LocalEnvState() const {
  const envs::VecEnvState vs = vec_->SaveState();
  std::string out;
  const uint64_t n = static_cast<uint64_t>(local_.size());
  PutRaw(&out, &n, 1);
  for (int j = 0; j < local_.size(); ++j) {
    PutRaw(&out, env_rng_[local_.lo + j].state(), 4);
    PutRaw(&out, &vs.episode[j], 1);
    const uint64_t len = vs.actions[j].size();
    PutRaw(&out, &len, 1);
    PutRaw(&out, vs.actions[j].data(), len);
  }
  return out;
}

void Trainer::Restore(const CheckpointData& d) {
  const envs::EnvSpec& sp = spec();
  const int E = cfg_.n_envs, od = sp.obs_dim, ad = sp.act_dim;
  const std::string& f = d.file();
  if (d.GetU64("meta/obs_dim") != uint64_t(od) || d.GetU64("meta/act_dim") != uint64_t(ad) ||
      d.String("meta/skill") != sp.name)
    throw InputError(f + ": checkpoint is for another environment (" + d.String("meta/skill") +
                     ")");
  const auto& hidden = d.U64("meta/hidden");
  if (std::vector<int>(hidden.begin(), hidden.end()) != cfg_.hidden)
    throw InputError(f + ": checkpoint network sizes differ from the config");
  auto load = [&](const std::string& name, Eigen::VectorXd& v, int64_t n) {
    const auto& x = d.F64(name, n);
    v = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  };
  load("model/params", params_, layout_.size);
  load("adam/m", adam_.m, layout_.size);
  load("adam/v", adam_.v, layout_.size);
  adam_.t = int64_t(d.GetU64("adam/t"));
  load("norm/obs_mean", obs_rms_.mean, od);
  load("norm/obs_var", obs_rms_.var, od);
  obs_rms_.count = d.GetF64("norm/obs_count");
  load("norm/ret_mean", ret_rms_.mean, 1);
  load("norm/ret_var", ret_rms_.var, 1);
  ret_rms_.count = d.GetF64("norm/ret_count");
  load("norm/ret", ret_, E);
  const auto& rs = d.U64("rng/env", int64_t{E} * 4);
  env_rng_.assign(E, Rng());
  for (int e = 0; e < E; ++e) env_rng_[e].set_state(&rs[size_t(e) * 4]);
  learner_rng_.set_state(d.U64("rng/learner", 4).data());
  envs::VecEnvState vs;
  vs.seed = d.GetU64("venv/seed");
  // This rank's block of the envs (the checkpoint holds all of them, whatever the rank count
  // that wrote it).
  const auto& episodes = d.U64("venv/episode", E);
  vs.episode.assign(episodes.begin() + local_.lo, episodes.begin() + local_.hi);
  const auto& lens = d.U64("venv/action_lens", E);
  const auto& acts = d.F64("venv/actions");
  size_t off = 0;
  for (int e = 0; e < E; ++e) {
    if (off + lens[e] > acts.size()) throw InputError(f + ": checkpoint action history is short");
    if (e >= local_.lo && e < local_.hi)
      vs.actions.emplace_back(acts.begin() + off, acts.begin() + off + lens[e]);
    off += lens[e];
  }
  steps_ = int64_t(d.GetU64("state/steps"));
  iterations_ = int64_t(d.GetU64("state/iterations"));
  n_updates_ = int64_t(d.GetU64("state/n_updates"));
  const auto& er = d.F64("ep/returns");
  const auto& el = d.F64("ep/lengths", er.size());
  const auto& es = d.F64("ep/success", er.size());
  ep_info_.clear();
  for (size_t i = 0; i < er.size(); ++i) ep_info_.push_back({er[i], el[i], es[i]});
  vec_->RestoreState(vs, loc_obs_.data());
  const auto& saved = d.F64("state/obs_raw", int64_t{E} * od);
  const double* mine = &saved[size_t(local_.lo) * od];
  const bool differs = std::memcmp(loc_obs_.data(), mine, sizeof(double) * loc_obs_.size()) != 0;
  if (dist_->AnyTrue(differs))
    throw JobFailed(f + ": replaying the saved episodes did not reproduce the saved "
                    "observations (non-deterministic environment?)");
  obs_raw_.assign(saved.begin(), saved.end());
  norm_.mean = obs_rms_.mean;
  norm_.var = obs_rms_.var;
  for (int e = 0; e < E; ++e) Normalize(&obs_raw_[size_t(e) * od], &obs_n_[size_t(e) * od]);
  RefreshActingNets();
}

CheckpointPolicy Trainer::Policy() const {
  CheckpointPolicy p;
  const envs::EnvSpec& sp = spec();
  p.skill = sp.name;
  p.obs_dim = sp.obs_dim;
  p.act_dim = sp.act_dim;
  p.obs_names = sp.obs_names;
  p.act_names = sp.act_names;
  ToMlp(layout_, params_.data(), true, &p.actor);
  p.log_std = params_.segment(layout_.log_std, sp.act_dim);
  p.obs_norm = norm_;
  p.train_config_yaml = train_yaml_;
  p.env_config_yaml = env_yaml_;
  p.seed = cfg_.seed;
  p.steps = steps_;
  p.version = version_;
  p.kind = "current";
  return p;
}

std::vector<envs::EpisodeMetrics> Trainer::Evaluate(int episodes, uint64_t seed) {
  if (eval_envs_.empty()) eval_envs_ = make_envs_(threads_);
  // The runtime's controller (as `eval --checkpoint` and `eval --policy`): the same action bit for
  // bit as the checkpoint's formula (ToPolicyData).
  const policies::PolicyController c(
      policies::Policy::FromData(ToPolicyData(Policy(), "trainer evaluation"), "trainer"));
  // Episode k depends on (seed, k) alone: each rank runs its block of the episodes.
  const Block mine = BlockOf(episodes, dist_->rank(), dist_->size());
  const std::vector<envs::EpisodeMetrics> local =
      RunEpisodes(eval_envs_, c, seed, mine.size(), mine.lo);
  if (dist_->size() == 1) return local;
  std::vector<double> packed(size_t(mine.size()) * kMetricLen), all(size_t(episodes) * kMetricLen);
  for (int j = 0; j < mine.size(); ++j) PackMetrics(local[j], &packed[size_t(j) * kMetricLen]);
  dist_->AllgatherItems(packed.data(), episodes, kMetricLen, all.data());
  std::vector<envs::EpisodeMetrics> out;
  for (int k = 0; k < episodes; ++k) out.push_back(UnpackMetrics(&all[size_t(k) * kMetricLen]));
  return out;
}

}  // namespace sa::ppo

#include "ppo/learner.h"

#include <algorithm>
#include <chrono>
#include <cmath>


namespace sa::ppo {

namespace {
constexpr double kHalfLog2Pi = 0.91893853320467274178;  // 0.5 log(2 pi)
using MapM = Eigen::Map<Eigen::MatrixXd>;
using CMapM = Eigen::Map<const Eigen::MatrixXd>;
using CMapV = Eigen::Map<const Eigen::VectorXd>;

// Batched forward of one MLP: h[l] = act(W_l h[l-1] + b_l), last layer linear.
void Forward(const std::vector<ParamLayout::Layer>& layers, const double* params,
             const Eigen::MatrixXd& x, std::vector<Eigen::MatrixXd>& h, int m) {
  for (size_t l = 0; l < layers.size(); ++l) {
    const auto& L = layers[l];
    CMapM w(params + L.w, L.out, L.in);
    CMapV b(params + L.b, L.out);
    auto out = h[l].leftCols(m);
    if (l == 0)
      out.noalias() = w * x.leftCols(m);
    else
      out.noalias() = w * h[l - 1].leftCols(m);
    out.colwise() += b;
    if (l + 1 < layers.size())
      policies::ActivateInPlace(policies::Activation::kTanh, out.data(), L.out * m);
  }
}
}  // namespace

double ClippedSurrogate(double advantage, double ratio, double clip, double* dloss_dlogratio) {
  const double s1 = advantage * ratio;
  const double s2 = advantage * std::clamp(ratio, 1.0 - clip, 1.0 + clip);
  // Inside [1-c, 1+c] (boundary included) s1 == s2 and the gradient flows; outside, the clipped
  // branch is the minimum exactly when it is constant, and the gradient is zero.
  if (s1 <= s2) {
    *dloss_dlogratio = -s1;  // d(-A r)/d log r = -A r
    return -s1;
  }
  *dloss_dlogratio = 0;
  return -s2;
}

Learner::Learner(const ParamLayout& layout, int max_batch, int shards, int threads, Dist* dist)
    : layout_(layout),
      max_batch_(max_batch),
      threads_(std::max(1, threads)),
      dist_(dist ? dist : &SingleProcess()) {
  shards = std::max(1, std::min(shards, max_batch));
  ws_.resize(shards);
  grads_.resize(layout.size + kStats, shards);
  sum_.resize(layout.size + kStats);
  const int m = (max_batch + shards - 1) / shards;
  const NetShape& s = layout.shape;
  for (int k = 0; k < shards; ++k) {
    Shard& w = ws_[k];
    w.grad = grads_.col(k).data();
    w.x.resize(s.obs_dim, m);
    w.a.resize(s.act_dim, m);
    for (const auto& l : layout.actor) w.ha.emplace_back(l.out, m);
    for (const auto& l : layout.critic) w.hc.emplace_back(l.out, m);
    w.d0.resize(layout.max_width, m);
    w.d1.resize(layout.max_width, m);
    w.logp_old.resize(m);
    w.adv.resize(m);
    w.ret.resize(m);
    w.inv_std.resize(s.act_dim);
  }
}

Learner::~Learner() = default;

// Backpropagates the delta of the last layer (in s.d0's top rows) through `layers`, writing
// the weight and bias gradients into `grad`.
double Learner::Backward(const std::vector<ParamLayout::Layer>& layers,
                         const std::vector<Eigen::MatrixXd>& h, Shard& s, int m,
                         const double* params, double* grad) {
  Eigen::MatrixXd* d = &s.d0;
  Eigen::MatrixXd* dn = &s.d1;
  for (int l = static_cast<int>(layers.size()) - 1; l >= 0; --l) {
    const auto& L = layers[l];
    auto dl = d->topLeftCorner(L.out, m);
    const Eigen::MatrixXd& in = l == 0 ? s.x : h[l - 1];
    MapM(grad + L.w, L.out, L.in).noalias() = dl * in.leftCols(m).transpose();
    Eigen::Map<Eigen::VectorXd>(grad + L.b, L.out) = dl.rowwise().sum();
    if (l > 0) {
      auto dp = dn->topLeftCorner(L.in, m);
      dp.noalias() = CMapM(params + L.w, L.out, L.in).transpose() * dl;
      // tanh' = 1 - tanh^2
      dp.array() *= 1.0 - in.leftCols(m).array().square();
      std::swap(d, dn);
    }
  }
  return 0;
}

void Learner::RunShard(Shard& s, const double* params, const RolloutView& data, const int* idx,
                       int m, double inv_batch, double adv_mean, double adv_inv_std,
                       const LossConfig& cfg) {
  const NetShape& sh = layout_.shape;
  const int od = sh.obs_dim, ad = sh.act_dim;
  for (int j = 0; j < m; ++j) {
    const int k = idx[j];
    std::copy(data.obs + int64_t{k} * od, data.obs + int64_t{k} * od + od, s.x.col(j).data());
    std::copy(data.actions + int64_t{k} * ad, data.actions + int64_t{k} * ad + ad,
              s.a.col(j).data());
    s.logp_old[j] = data.log_probs[k];
    s.adv[j] = (data.advantages[k] - adv_mean) * adv_inv_std;
    s.ret[j] = data.returns[k];
  }
  Forward(layout_.actor, params, s.x, s.ha, m);
  Forward(layout_.critic, params, s.x, s.hc, m);

  // Policy head: z = (a - mu) / sigma, logp = -0.5 |z|^2 - sum log sigma - k/2 log 2 pi.
  CMapV log_std(params + layout_.log_std, ad);
  double sum_log_std = 0;
  for (int k = 0; k < ad; ++k) {
    sum_log_std += log_std[k];
    s.inv_std[k] = std::exp(-log_std[k]);
  }
  const Eigen::MatrixXd& mu = s.ha.back();
  auto dmu = s.d0.topLeftCorner(ad, m);
  double* g_log_std = s.grad + layout_.log_std;
  for (int k = 0; k < ad; ++k) g_log_std[k] = 0;
  double pg = 0, kl = 0, clipped = 0;
  for (int j = 0; j < m; ++j) {
    double zz = 0;
    for (int k = 0; k < ad; ++k) {
      const double z = (s.a(k, j) - mu(k, j)) * s.inv_std[k];
      dmu(k, j) = z;
      zz += z * z;
    }
    const double logp = -0.5 * zz - sum_log_std - ad * kHalfLog2Pi;
    const double log_ratio = logp - s.logp_old[j];
    const double ratio = std::exp(log_ratio);
    double dl_dlogp;
    pg += ClippedSurrogate(s.adv[j], ratio, cfg.clip_range, &dl_dlogp);
    kl += (ratio - 1.0) - log_ratio;
    clipped += std::fabs(ratio - 1.0) > cfg.clip_range ? 1.0 : 0.0;
    const double g = dl_dlogp * inv_batch;
    // d logp / d mu_k = z_k / sigma_k; d logp / d log_sigma_k = z_k^2 - 1
    for (int k = 0; k < ad; ++k) {
      const double z = dmu(k, j);
      g_log_std[k] += g * (z * z - 1.0);
      dmu(k, j) = g * z * s.inv_std[k];
    }
  }
  Backward(layout_.actor, s.ha, s, m, params, s.grad);

  // Value head: vf_coef * mean (V - R)^2.
  const Eigen::MatrixXd& v = s.hc.back();
  auto dv = s.d0.topLeftCorner(1, m);
  double vs = 0;
  for (int j = 0; j < m; ++j) {
    const double e = v(0, j) - s.ret[j];
    vs += e * e;
    dv(0, j) = 2.0 * cfg.vf_coef * e * inv_batch;
  }
  Backward(layout_.critic, s.hc, s, m, params, s.grad);
  double* stats = s.grad + layout_.size;
  stats[0] = pg;
  stats[1] = vs;
  stats[2] = kl;
  stats[3] = clipped;
}

LossStats Learner::LossAndGradient(const double* params, const RolloutView& data, const int* idx,
                                   int n, const LossConfig& cfg, double* grad) {
  const int shards = std::min(static_cast<int>(ws_.size()), n);
  double adv_mean = 0, adv_inv_std = 1;
  if (cfg.normalize_advantage && n > 1) {
    for (int j = 0; j < n; ++j) adv_mean += data.advantages[idx[j]];
    adv_mean /= n;
    double var = 0;
    for (int j = 0; j < n; ++j) {
      const double e = data.advantages[idx[j]] - adv_mean;
      var += e * e;
    }
    adv_inv_std = 1.0 / (std::sqrt(var / (n - 1)) + 1e-8);
  }
  const double inv_batch = 1.0 / n;
  // This rank's contiguous block of the shards (all of them on one process).
  const Block mine = BlockOf(shards, dist_->rank(), dist_->size());
  const int local = mine.size();
#ifdef SA_HAVE_OPENMP
#pragma omp parallel for num_threads(std::max(1, std::min(threads_, local))) schedule(static) if (threads_ > 1)
#endif
  for (int j = 0; j < local; ++j) {
    const int s = mine.lo + j;
    const int lo = static_cast<int>(int64_t{n} * s / shards);
    const int hi = static_cast<int>(int64_t{n} * (s + 1) / shards);
    RunShard(ws_[s], params, data, idx + lo, hi - lo, inv_batch, adv_mean, adv_inv_std, cfg);
  }
  // Fixed-order reduction: shard 0 + shard 1 + ..., the same bits whichever rank holds a shard.
  const double t0 = std::chrono::duration<double>(
      std::chrono::steady_clock::now().time_since_epoch()).count();
  const int len = layout_.size + kStats;
  dist_->SumItemsInOrder(grads_.data() + size_t(mine.lo) * len, shards, len, sum_.data());
  comm_s_ += std::chrono::duration<double>(
                 std::chrono::steady_clock::now().time_since_epoch()).count() - t0;
  std::copy(sum_.data(), sum_.data() + layout_.size, grad);
  LossStats st;
  const double* tail = sum_.data() + layout_.size;
  const double pg = tail[0], vs = tail[1], kl = tail[2], cl = tail[3];
  const int ad = layout_.shape.act_dim;
  double entropy = 0;
  for (int k = 0; k < ad; ++k) {
    entropy += 0.5 + kHalfLog2Pi + params[layout_.log_std + k];
    grad[layout_.log_std + k] -= cfg.ent_coef;  // d(-ent_coef * entropy)/d log_std
  }
  st.pg_loss = pg * inv_batch;
  st.value_loss = vs * inv_batch;
  st.entropy = entropy;
  st.approx_kl = kl * inv_batch;
  st.clip_fraction = cl * inv_batch;
  st.loss = st.pg_loss - cfg.ent_coef * entropy + cfg.vf_coef * st.value_loss;
  return st;
}

void Learner::Values(const double* params, const double* obs, int n, double* values) {
  Shard& s = ws_[0];
  const int cap = static_cast<int>(s.x.cols());
  const int od = layout_.shape.obs_dim;
  for (int lo = 0; lo < n; lo += cap) {
    const int m = std::min(cap, n - lo);
    s.x.leftCols(m) = CMapM(obs + int64_t{lo} * od, od, m);
    Forward(layout_.critic, params, s.x, s.hc, m);
    for (int j = 0; j < m; ++j) values[lo + j] = s.hc.back()(0, j);
  }
}

double ClipGradNorm(double* grad, int n, double max_norm) {
  Eigen::Map<Eigen::VectorXd> g(grad, n);
  double sq = 0;
  for (int i = 0; i < n; ++i) sq += grad[i] * grad[i];
  const double norm = std::sqrt(sq);
  const double coef = max_norm / (norm + 1e-6);
  if (coef < 1.0) g *= coef;
  return norm;
}

void Adam::Step(double lr, const double* grad, double* params) {
  ++t;
  const double bc1 = 1.0 - std::pow(beta1, static_cast<double>(t));
  const double bc2 = 1.0 - std::pow(beta2, static_cast<double>(t));
  const double step = lr / bc1;
  const double sqrt_bc2 = std::sqrt(bc2);
  const int n = static_cast<int>(m.size());
  double* __restrict mm = m.data();
  double* __restrict vv = v.data();
  for (int i = 0; i < n; ++i) {
    const double g = grad[i];
    mm[i] = beta1 * mm[i] + (1.0 - beta1) * g;
    vv[i] = beta2 * vv[i] + (1.0 - beta2) * g * g;
    params[i] -= step * mm[i] / (std::sqrt(vv[i]) / sqrt_bc2 + eps);
  }
}

}  // namespace sa::ppo

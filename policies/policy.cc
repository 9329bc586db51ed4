#include "policies/policy.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "common/config.h"
#include "common/rng.h"
#include "policies/checksum.h"
#include "sa_version.h"

namespace sa::policies {
namespace {

[[noreturn]] void Fail(const std::string& where, const std::string& dataset,
                       const std::string& problem) {
  throw InputError(where + ": dataset '" + dataset + "': " + problem);
}

void CheckSize(const std::string& where, const std::string& dataset, size_t got, size_t want) {
  if (got != want) {
    Fail(where, dataset,
         "expected " + std::to_string(want) + " values, found " + std::to_string(got));
  }
}

void CheckFinite(const std::string& where, const std::string& dataset, const double* v,
                 size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) {
      std::ostringstream os;
      os << "value " << i << " is " << v[i] << " (weights must be finite)";
      Fail(where, dataset, os.str());
    }
  }
}

void CheckFinite(const std::string& where, const std::string& dataset,
                 const std::vector<double>& v) {
  CheckFinite(where, dataset, v.data(), v.size());
}

std::string LayerName(size_t i) { return "/actor/layer_" + std::to_string(i); }

// SplitMix64 (common/rng.h): fully specified, so a random policy is the same on every platform.
double Uniform(uint64_t& s) { return (SplitMixNext(s) >> 11) * 0x1.0p-53; }

}  // namespace

void FillDefaults(PolicyData& d) {
  const size_t a = static_cast<size_t>(std::max(0, d.act_dim()));
  const size_t o = static_cast<size_t>(std::max(0, d.obs_dim()));
  if (d.action_scale.empty()) d.action_scale.assign(a, 1.0);
  if (d.action_offset.empty()) d.action_offset.assign(a, 0.0);
  if (d.action_low.empty()) d.action_low.assign(a, -1.0);
  if (d.action_high.empty()) d.action_high.assign(a, 1.0);
  if (d.obs_norm.mean.empty()) d.obs_norm.mean.assign(o, 0.0);
  if (d.obs_norm.var.empty()) d.obs_norm.var.assign(o, 1.0);
}

void ValidatePolicyData(const PolicyData& d, const std::string& where) {
  if (d.actor.layers.empty()) Fail(where, "/actor", "the actor has no layers");
  for (size_t i = 0; i < d.actor.layers.size(); ++i) {
    const DenseLayer& l = d.actor.layers[i];
    if (l.w.rows() < 1 || l.w.cols() < 1) Fail(where, LayerName(i) + "/kernel", "empty kernel");
    if (i > 0 && l.w.cols() != d.actor.layers[i - 1].w.rows()) {
      Fail(where, LayerName(i) + "/kernel",
           "input size " + std::to_string(l.w.cols()) + " does not match layer " +
               std::to_string(i - 1) + "'s output size " +
               std::to_string(d.actor.layers[i - 1].w.rows()));
    }
    CheckSize(where, LayerName(i) + "/bias", l.b.size(), l.w.rows());
    CheckFinite(where, LayerName(i) + "/kernel", l.w.data(), l.w.size());
    CheckFinite(where, LayerName(i) + "/bias", l.b.data(), l.b.size());
  }
  const size_t o = d.obs_dim(), a = d.act_dim();
  CheckSize(where, "/obs/names", d.obs_names.size(), o);
  CheckSize(where, "/action/names", d.act_names.size(), a);
  CheckSize(where, "/obs/mean", d.obs_norm.mean.size(), o);
  CheckSize(where, "/obs/var", d.obs_norm.var.size(), o);
  CheckFinite(where, "/obs/mean", d.obs_norm.mean);
  CheckFinite(where, "/obs/var", d.obs_norm.var);
  for (size_t i = 0; i < o; ++i) {
    if (d.obs_norm.var[i] < 0) Fail(where, "/obs/var", "value " + std::to_string(i) + " < 0");
  }
  if (!(d.obs_norm.clip > 0) || !std::isfinite(d.obs_norm.clip))
    Fail(where, "/obs", "attribute 'clip' must be finite and > 0");
  if (!(d.obs_norm.eps > 0) || !std::isfinite(d.obs_norm.eps))
    Fail(where, "/obs", "attribute 'epsilon' must be finite and > 0");
  const std::pair<const char*, const std::vector<double>*> act_vectors[] = {
      {"/action/scale", &d.action_scale}, {"/action/offset", &d.action_offset},
      {"/action/low", &d.action_low},     {"/action/high", &d.action_high},
      {"/action/log_std", &d.log_std}};
  for (const auto& [name, v] : act_vectors) {
    CheckSize(where, name, v->size(), a);
    CheckFinite(where, name, *v);
  }
  for (size_t k = 0; k < a; ++k) {
    if (!(d.action_low[k] <= d.action_high[k]))
      Fail(where, "/action/low", "low > high for component " + std::to_string(k));
  }
  if (d.reference_count < 0) Fail(where, "/reference/obs", "negative count");
  const size_t n = d.reference_count;
  CheckSize(where, "/reference/obs", d.reference_obs.size(), n * o);
  CheckSize(where, "/reference/actor_output", d.reference_actor_output.size(), n * a);
  CheckSize(where, "/reference/action", d.reference_action.size(), n * a);
  CheckFinite(where, "/reference/obs", d.reference_obs);
  CheckFinite(where, "/reference/actor_output", d.reference_actor_output);
  CheckFinite(where, "/reference/action", d.reference_action);
}

uint32_t WeightsChecksum(const PolicyData& d) {
  // Little-endian float64 bytes; x86-64 and every platform we build on are little-endian.
  static_assert(sizeof(double) == 8);
  uint32_t crc = 0;
  auto add = [&crc](const double* v, size_t n) { crc = Crc32(v, n * sizeof(double), crc); };
  for (const DenseLayer& l : d.actor.layers) {
    add(l.w.data(), l.w.size());  // Eigen column-major (out x in) == row-major [in][out]
    add(l.b.data(), l.b.size());
  }
  add(d.obs_norm.mean.data(), d.obs_norm.mean.size());
  add(d.obs_norm.var.data(), d.obs_norm.var.size());
  add(&d.obs_norm.clip, 1);
  add(&d.obs_norm.eps, 1);
  add(d.action_scale.data(), d.action_scale.size());
  add(d.action_offset.data(), d.action_offset.size());
  add(d.action_low.data(), d.action_low.size());
  add(d.action_high.data(), d.action_high.size());
  add(d.log_std.data(), d.log_std.size());
  return crc;
}

PolicyData RandomPolicyData(int obs_dim, const std::vector<int>& hidden, int act_dim,
                            uint64_t seed) {
  PolicyData d;
  d.skill = "RANDOM";
  uint64_t s = seed;
  auto normal = [&s] {  // Box-Muller from splitmix64: reproducible everywhere
    const double u1 = 1.0 - Uniform(s), u2 = Uniform(s);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  };
  std::vector<int> dims = {obs_dim};
  dims.insert(dims.end(), hidden.begin(), hidden.end());
  dims.push_back(act_dim);
  for (size_t i = 0; i + 1 < dims.size(); ++i) {
    DenseLayer l;
    l.w.resize(dims[i + 1], dims[i]);
    l.b.resize(dims[i + 1]);
    const double gain = (i + 2 == dims.size() ? 0.5 : 1.4) / std::sqrt(double(dims[i]));
    for (Eigen::Index k = 0; k < l.w.size(); ++k) l.w.data()[k] = gain * normal();
    for (Eigen::Index k = 0; k < l.b.size(); ++k) l.b[k] = 0.1 * normal();
    d.actor.layers.push_back(std::move(l));
  }
  for (int i = 0; i < obs_dim; ++i) {
    d.obs_names.push_back("obs_" + std::to_string(i));
    d.obs_norm.mean.push_back(0.2 * normal());
    d.obs_norm.var.push_back(0.5 + Uniform(s));
  }
  for (int k = 0; k < act_dim; ++k) {
    d.act_names.push_back("act_" + std::to_string(k));
    d.log_std.push_back(-0.5 + 0.1 * normal());
  }
  d.train_config_yaml = "# random weights, seed " + std::to_string(seed) + "\n";
  d.seed = seed;
  d.producer = "skillagent " SA_VERSION;
  d.source = "random";
  FillDefaults(d);
  return d;
}

std::string PrecisionName(Precision p) {
  return p == Precision::kFloat32 ? "float32" : "float64";
}

bool ParsePrecision(const std::string& name, Precision* p) {
  if (name == "float64") {
    *p = Precision::kFloat64;
    return true;
  }
  if (name == "float32") {
    *p = Precision::kFloat32;
    return true;
  }
  return false;
}

void PolicyWorkspace::Resize(const Policy& p) {
  mlp_.Resize(p.data().actor);
  obs_n_.assign(p.obs_dim(), 0.0);
  mu_.assign(p.act_dim(), 0.0);
  noise_.assign(p.act_dim(), 0.0);
  mlp_f32_.Resize(p.actor_float32());
  obs_f32_.assign(p.obs_dim(), 0.0f);
  mu_f32_.assign(p.act_dim(), 0.0f);
}

Policy::Policy(PolicyData data, std::string source)
    : data_(std::move(data)), source_(std::move(source)) {
  obs_std_.resize(data_.obs_dim());
  for (int i = 0; i < data_.obs_dim(); ++i)
    obs_std_[i] = std::sqrt(data_.obs_norm.var[i] + data_.obs_norm.eps);
  act_std_.resize(data_.act_dim());
  for (int k = 0; k < data_.act_dim(); ++k) {
    act_std_[k] = std::exp(data_.log_std[k]);
    if (data_.action_scale[k] != 1.0 || data_.action_offset[k] != 0.0) affine_ = true;
  }
  actor_f32_ = ToFloat32(data_.actor);
  for (int i = 0; i < data_.obs_dim(); ++i) {
    obs_mean_f32_.push_back(static_cast<float>(data_.obs_norm.mean[i]));
    obs_inv_std_f32_.push_back(static_cast<float>(1.0 / obs_std_[i]));
  }
  obs_clip_f32_ = static_cast<float>(data_.obs_norm.clip);
}

std::shared_ptr<const Policy> Policy::FromData(PolicyData data, const std::string& source) {
  FillDefaults(data);
  ValidatePolicyData(data, source);
  std::shared_ptr<const Policy> p(new Policy(std::move(data), source));
  p->VerifyReference();
  return p;
}

void Policy::Normalize(const double* obs, double* z) const {
  const int n = obs_dim();
  if (!data_.obs_norm.enabled) {
    std::memcpy(z, obs, sizeof(double) * n);
    return;
  }
  const double* mean = data_.obs_norm.mean.data();
  const double* sd = obs_std_.data();
  const double c = data_.obs_norm.clip;
  for (int i = 0; i < n; ++i) z[i] = std::clamp((obs[i] - mean[i]) / sd[i], -c, c);
}

void Policy::NormalizeFloat32(const double* obs, float* z) const {
  const int n = obs_dim();
  if (!data_.obs_norm.enabled) {
    for (int i = 0; i < n; ++i) z[i] = static_cast<float>(obs[i]);
    return;
  }
  const float* mean = obs_mean_f32_.data();
  const float* inv_sd = obs_inv_std_f32_.data();
  const float c = obs_clip_f32_;
  for (int i = 0; i < n; ++i)
    z[i] = std::clamp((static_cast<float>(obs[i]) - mean[i]) * inv_sd[i], -c, c);
}

void Policy::Finish(const double* mu, double* action) const {
  const int n = act_dim();
  const double* lo = data_.action_low.data();
  const double* hi = data_.action_high.data();
  if (affine_) {
    const double* s = data_.action_scale.data();
    const double* o = data_.action_offset.data();
    for (int k = 0; k < n; ++k) action[k] = std::clamp(o[k] + s[k] * mu[k], lo[k], hi[k]);
  } else {
    for (int k = 0; k < n; ++k) action[k] = std::clamp(mu[k], lo[k], hi[k]);
  }
}

void Policy::ActorOutput(const double* obs, PolicyWorkspace& ws, double* mu) const {
  Normalize(obs, ws.obs_n_.data());
  MlpForward(data_.actor, ws.obs_n_.data(), ws.mlp_, mu);
}

void Policy::Act(const double* obs, PolicyWorkspace& ws, double* action) const {
  ActorOutput(obs, ws, ws.mu_.data());
  Finish(ws.mu_.data(), action);
}

void Policy::ActorOutputFloat32(const double* obs, PolicyWorkspace& ws, double* mu) const {
  NormalizeFloat32(obs, ws.obs_f32_.data());
  MlpForward(actor_f32_, ws.obs_f32_.data(), ws.mlp_f32_, ws.mu_f32_.data());
  for (int k = 0; k < act_dim(); ++k) mu[k] = ws.mu_f32_[k];
}

void Policy::ActFloat32(const double* obs, PolicyWorkspace& ws, double* action) const {
  ActorOutputFloat32(obs, ws, ws.mu_.data());
  Finish(ws.mu_.data(), action);
}

void Policy::ActWithNoise(const double* obs, const double* noise, PolicyWorkspace& ws,
                          double* action) const {
  ActorOutput(obs, ws, ws.mu_.data());
  double* mu = ws.mu_.data();
  for (int k = 0; k < act_dim(); ++k) mu[k] = mu[k] + act_std_[k] * noise[k];
  Finish(mu, action);
}

void Policy::VerifyReference() const {
  PolicyWorkspace ws(*this);
  const int o = obs_dim(), a = act_dim();
  std::vector<double> mu(a), act(a);
  auto check = [&](const char* dataset, int row, const double* got, const double* want) {
    for (int k = 0; k < a; ++k) {
      if (std::fabs(got[k] - want[k]) <= 1e-9 * (1.0 + std::fabs(want[k]))) continue;
      std::ostringstream os;
      os.precision(17);
      os << source_ << ": dataset '" << dataset << "': row " << row << " component " << k
         << ": the file says " << want[k] << " but this policy computes " << got[k]
         << " (the file does not reproduce its own reference set)";
      throw InputError(os.str());
    }
  };
  for (int r = 0; r < data_.reference_count; ++r) {
    const double* obs = data_.reference_obs.data() + size_t(r) * o;
    ActorOutput(obs, ws, mu.data());
    check("/reference/actor_output", r, mu.data(),
          data_.reference_actor_output.data() + size_t(r) * a);
    Act(obs, ws, act.data());
    check("/reference/action", r, act.data(), data_.reference_action.data() + size_t(r) * a);
  }
  VerifyFloat32();
}

void Policy::VerifyFloat32() const {
  PolicyWorkspace ws(*this);
  const int o = obs_dim(), a = act_dim();
  std::vector<double> got(a);
  float32_problem_.clear();
  float32_max_deviation_ = 0;
  auto check = [&](const char* dataset, int row, const double* want) {
    for (int k = 0; k < a; ++k) {
      const double dev = std::fabs(got[k] - want[k]) / (1.0 + std::fabs(want[k]));
      float32_max_deviation_ = std::max(float32_max_deviation_, dev);
      if (dev <= kFloat32Tolerance || !float32_problem_.empty()) continue;
      std::ostringstream os;
      os.precision(17);
      os << source_ << ": dataset '" << dataset << "': row " << row << " component " << k
         << ": the file says " << want[k] << " but the float32 path computes " << got[k]
         << " (beyond the float32 tolerance " << kFloat32Tolerance
         << " (1 + |value|); use float64 for this policy)";
      float32_problem_ = os.str();
    }
  };
  for (int r = 0; r < data_.reference_count; ++r) {
    const double* obs = data_.reference_obs.data() + size_t(r) * o;
    ActorOutputFloat32(obs, ws, got.data());
    check("/reference/actor_output", r, data_.reference_actor_output.data() + size_t(r) * a);
    ActFloat32(obs, ws, got.data());
    check("/reference/action", r, data_.reference_action.data() + size_t(r) * a);
  }
}

}  // namespace sa::policies

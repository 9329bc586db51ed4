#include "ppo/model.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

namespace sa::ppo {

ParamLayout::ParamLayout(const NetShape& s) : shape(s) {
  int off = 0;
  auto add = [&](std::vector<Layer>& v, int in, int out) {
    Layer l;
    l.in = in;
    l.out = out;
    l.w = off;
    off += in * out;
    l.b = off;
    off += out;
    v.push_back(l);
    max_width = std::max({max_width, in, out});
  };
  int in = s.obs_dim;
  for (int h : s.hidden) {
    add(actor, in, h);
    in = h;
  }
  add(actor, in, s.act_dim);
  log_std = off;
  off += s.act_dim;
  in = s.obs_dim;
  for (int h : s.hidden) {
    add(critic, in, h);
    in = h;
  }
  add(critic, in, 1);
  size = off;
}

void Orthogonal(int rows, int cols, double gain, Rng& rng, double* w) {
  const bool transpose = rows < cols;
  const int r = transpose ? cols : rows, c = transpose ? rows : cols;
  Eigen::MatrixXd a(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) a(i, j) = rng.Normal();
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(r, c);
  const Eigen::MatrixXd& rr = qr.matrixQR();
  for (int j = 0; j < c; ++j)
    if (rr(j, j) < 0) q.col(j) *= -1.0;
  Eigen::Map<Eigen::MatrixXd> out(w, rows, cols);
  if (transpose)
    out = gain * q.transpose();
  else
    out = gain * q;
}

void InitParams(const ParamLayout& layout, double log_std_init, Rng& rng, double* params) {
  auto init = [&](const std::vector<ParamLayout::Layer>& layers, double head_gain) {
    for (size_t i = 0; i < layers.size(); ++i) {
      const auto& l = layers[i];
      const double gain = i + 1 == layers.size() ? head_gain : std::sqrt(2.0);
      Orthogonal(l.out, l.in, gain, rng, params + l.w);
      std::fill(params + l.b, params + l.b + l.out, 0.0);
    }
  };
  init(layout.actor, 0.01);
  std::fill(params + layout.log_std, params + layout.log_std + layout.shape.act_dim, log_std_init);
  init(layout.critic, 1.0);
}

void ToMlp(const ParamLayout& layout, const double* params, bool actor, policies::Mlp* mlp) {
  const auto& layers = actor ? layout.actor : layout.critic;
  mlp->activation = policies::Activation::kTanh;
  mlp->layers.resize(layers.size());
  for (size_t i = 0; i < layers.size(); ++i) {
    const auto& l = layers[i];
    mlp->layers[i].w = Eigen::Map<const Eigen::MatrixXd>(params + l.w, l.out, l.in);
    mlp->layers[i].b = Eigen::Map<const Eigen::VectorXd>(params + l.b, l.out);
  }
}

}  // namespace sa::ppo

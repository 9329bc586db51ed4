#include "ppo/running_stats.h"

namespace sa::ppo {

void RunningMeanStd::Update(const double* x, int n) {
  if (n <= 0) return;
  const int d = static_cast<int>(mean.size());
  // Batch mean and (population) variance, accumulated in sample order.
  for (int k = 0; k < d; ++k) {
    double m = 0;
    for (int i = 0; i < n; ++i) m += x[i * d + k];
    m /= n;
    double v = 0;
    for (int i = 0; i < n; ++i) {
      const double e = x[i * d + k] - m;
      v += e * e;
    }
    v /= n;
    const double delta = m - mean[k];
    const double tot = count + n;
    const double new_mean = mean[k] + delta * n / tot;
    const double m2 = var[k] * count + v * n + delta * delta * count * n / tot;
    mean[k] = new_mean;
    var[k] = m2 / tot;
  }
  count += n;
}

}  // namespace sa::ppo

#include "ppo/gae.h"

namespace sa::ppo {

void ComputeGae(int steps, int envs, const double* rewards, const double* values,
                const unsigned char* done, const double* last_values, double gamma, double lambda,
                double* advantages, double* returns) {
  for (int e = 0; e < envs; ++e) {
    double last_gae = 0;
    for (int t = steps - 1; t >= 0; --t) {
      const int i = t * envs + e;
      const double next_value = t == steps - 1 ? last_values[e] : values[i + envs];
      const double not_done = done[i] ? 0.0 : 1.0;
      const double delta = rewards[i] + gamma * next_value * not_done - values[i];
      last_gae = delta + gamma * lambda * not_done * last_gae;
      advantages[i] = last_gae;
      returns[i] = last_gae + values[i];
    }
  }
}

}  // namespace sa::ppo

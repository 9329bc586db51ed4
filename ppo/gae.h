// Generalised advantage estimation (Schulman et al. 2016) over a rollout of T steps x E envs.
#pragma once

namespace sa::ppo {

/// All arrays are T x E, step-major (index t*E + e). `done[t*E+e]` is 1 when the episode of env
/// e ended at step t (terminated or truncated; truncation is bootstrapped in the reward by the
/// caller, as SB3 does). `last_values` (E) are the values of the observations after step T-1.
/// Writes advantages and returns (= advantages + values).
void ComputeGae(int steps, int envs, const double* rewards, const double* values,
                const unsigned char* done, const double* last_values, double gamma, double lambda,
                double* advantages, double* returns);

}  // namespace sa::ppo

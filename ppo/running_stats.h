// Running mean and variance over batches (the parallel algorithm of Chan et al., as SB3's
// RunningMeanStd, including its initial count of 1e-4), used for observation normalisation and
// for the return-based reward scaling of VecNormalize.
#pragma once

#include <Eigen/Core>

namespace sa::ppo {

struct RunningMeanStd {
  Eigen::VectorXd mean;
  Eigen::VectorXd var;
  double count = 1e-4;

  void Init(int dim) {
    mean = Eigen::VectorXd::Zero(dim);
    var = Eigen::VectorXd::Ones(dim);
    count = 1e-4;
  }
  /// Updates with `n` samples of dim values each, stored row by row (sample i at x + i*dim).
  void Update(const double* x, int n);
};

}  // namespace sa::ppo

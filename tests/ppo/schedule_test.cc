// lr_schedule: linear and target_kl, which every shipped train config (configs/train/) uses: the
// learning rate of each iteration follows the schedule exactly and reaches the optimiser, and the
// KL early stop ends an update's epochs early.
#include <gtest/gtest.h>

#include <vector>

#include "ppo/trainer.h"
#include "toy_env.h"

namespace sa::ppo {
namespace {

TrainConfig Config(const std::string& extra) {
  return ParseTrainConfig(
      "env: toy.yaml\n"
      "n_envs: 4\n"
      "total_steps: 2048\n"
      "seed: 5\n"
      "ppo: {n_steps: 128, batch_size: 128, n_epochs: 4, learning_rate: 3.0e-3" + extra + "}\n"
      "eval: {every_steps: 0, episodes: 1}\n",
      "toy.yaml");
}

EnvFactory Toy() {
  return [](int n) { return testing::MakeToyEnvs(n); };
}

std::vector<double> Params(const Trainer& t) { return t.Save("last").F64("model/params"); }

// lr_i = lr * (1 - steps before iteration i / total_steps): 3e-3, 2.25e-3, 1.5e-3, 0.75e-3 for
// the 4 iterations of 512 steps; the first iteration (lr unchanged) equals a constant-lr run's,
// the second does not.
TEST(Schedule, LinearLearningRateFallsToZeroAtTheBudget) {
  Trainer linear(Config(", lr_schedule: linear"), Toy(), 1);
  Trainer constant(Config(", lr_schedule: constant"), Toy(), 1);
  linear.Start();
  constant.Start();
  const double expected[] = {3e-3, 3e-3 * 0.75, 3e-3 * 0.5, 3e-3 * 0.25};
  for (int i = 0; i < 4; ++i) {
    const IterationStats a = linear.Iterate();
    const IterationStats b = constant.Iterate();
    EXPECT_DOUBLE_EQ(a.learning_rate, expected[i]) << "iteration " << i + 1;
    EXPECT_EQ(b.learning_rate, 3e-3);
    if (i == 0) {
      EXPECT_EQ(Params(linear), Params(constant)) << "same lr, same first update";
    }
    if (i == 1) {
      EXPECT_NE(Params(linear), Params(constant)) << "the lower lr reached Adam";
    }
  }
  EXPECT_EQ(linear.steps(), 2048);
}

// target_kl: the epochs stop at the first minibatch whose approximate KL exceeds 1.5 target_kl
// (SB3's rule); without it all 4 epochs of 512 samples run.
TEST(Schedule, TargetKlStopsTheEpochsEarly) {
  Trainer free(Config(""), Toy(), 1);
  Trainer tight(Config(", target_kl: 1.0e-6"), Toy(), 1);
  free.Start();
  tight.Start();
  const IterationStats a = free.Iterate();
  const IterationStats b = tight.Iterate();
  EXPECT_FALSE(a.kl_stopped);
  EXPECT_EQ(a.sample_epochs, 4 * 512);
  EXPECT_TRUE(b.kl_stopped);
  // The first minibatch (the policy still the rollout's: KL 0) steps; a later one stops.
  EXPECT_GT(b.sample_epochs, 128);
  EXPECT_LT(b.sample_epochs, 4 * 512);
  EXPECT_GT(b.approx_kl, 0.0);
  EXPECT_NE(Params(tight), Params(free)) << "fewer optimiser steps, other weights";
}

}  // namespace
}  // namespace sa::ppo

#include "policies/policy_controller.h"

#include <gtest/gtest.h>

#include <cstring>

#include "tests/support/alloc_counter.h"

namespace sa::policies {
namespace {

TEST(PolicyController, ActsLikeThePolicyAndClonesShareWeights) {
  auto policy = Policy::FromData(RandomPolicyData(10, {64, 64}, 3, 21));
  PolicyController c(policy);
  EXPECT_EQ(c.name(), "policy");
  std::unique_ptr<policies::Controller> clone = c.Clone();
  PolicyWorkspace ws(*policy);
  double obs[10] = {0.3, -0.2, 0.1, 0, 1, -1, 0.5, 0.25, -0.75, 2};
  double a[3], b[3], want[3];
  c.Reset();
  policy->Act(obs, ws, want);
  const uint64_t before = testing::AllocationCount();
  c.Act(obs, a);
  clone->Act(obs, b);
  EXPECT_EQ(testing::AllocationCount(), before);
  EXPECT_EQ(0, std::memcmp(a, want, sizeof(a)));
  EXPECT_EQ(0, std::memcmp(b, want, sizeof(b)));
  EXPECT_EQ(&static_cast<PolicyController*>(clone.get())->policy(), policy.get());
}

}  // namespace
}  // namespace sa::policies

#include "skills/notation.h"

#include <gtest/gtest.h>

#include <string>

namespace sa::skills {
namespace {

std::string ParseError(const std::string& text) {
  try {
    ParseReward(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Notation, FormatsOrRvAsSection37Prints) {
  EXPECT_EQ(FormatProgram(CompileSkill("OR-RV")),
            "if F-t > delta-collision, then penalty\n"
            "if F-u > delta-collision, then penalty\n"
            "if F+s < delta-zero AND S = goal-s, then reward\n");
}

TEST(Notation, FormatsPhasedSkillsWithAfterTransitionBlocks) {
  EXPECT_EQ(FormatProgram(CompileSkill("OT-NC"), "  "),
            "  if F-u > delta-collision, then penalty\n"
            "  if NOT(AfterTransition):\n"
            "    if F-t > delta-collision, then penalty\n"
            "    if F-t < delta-zero, then penalty\n"
            "  else:\n"
            "    if S = goal-s AND F-t < delta-zero AND T = goal-t AND F-u < delta-zero AND "
            "U = goal-u, then reward\n");
  EXPECT_EQ(FormatRule(GetRule(RuleId::kB9), Axis::kU),
            "if NOT(AfterTransition):\n"
            "  if |U - feature-u| > delta-gap, then penalty\n"
            "else:\n"
            "  if F-u > delta-collision, then penalty\n");
}

TEST(Notation, EveryProgramRoundTrips) {
  for (const Skill& s : Skills()) {
    const RewardProgram p = Compile(s);
    auto diff = Diff(SpecOf(p), ParseReward(FormatProgram(p)));
    EXPECT_TRUE(diff.empty()) << s.name << ": " << diff.front();
  }
}

TEST(Notation, EveryRuleRoundTripsOnEveryAllowedAxis) {
  for (const Rule& r : Rules()) {
    for (Axis a : {Axis::kS, Axis::kT, Axis::kU}) {
      if (r.along_motion != (a == Axis::kS)) continue;
      auto diff = Diff(SpecOf(r, a), ParseReward(FormatRule(r, a)));
      EXPECT_TRUE(diff.empty()) << RuleName(r.id) << ": " << diff.front();
    }
  }
}

TEST(Notation, FlatAfterTransitionFormAndLabels) {
  RewardSpec spec = ParseReward(
      "B9: if NOT(AfterTransition) AND |T - feature-t| > delta-gap,\n"
      "      then penalty\n"
      "    if AfterTransition AND F-t > delta-collision, then penalty\n"
      "if S = goal-s, then reward\n");
  ASSERT_EQ(spec.penalties.size(), 2u);
  EXPECT_EQ(spec.reward_phase, Phase::kAlways);
  EXPECT_TRUE(
      Diff(SpecOf(GetRule(RuleId::kB9), Axis::kT), RewardSpec{spec.penalties, {}, Phase::kAlways})
          .empty());
}

TEST(Notation, DiffNamesTheDifferences) {
  RewardSpec derived = SpecOf(CompileSkill("PC-PR"));
  RewardSpec printed = ParseReward(
      "if F-t > delta-collision, then penalty\n"
      "if S = goal-s AND T = goal-t, then reward\n");
  auto diff = Diff(derived, printed);
  EXPECT_EQ(diff, (std::vector<std::string>{
                      "penalty only in derived: [always] F-t < delta-zero",
                      "penalty only in derived: [after-transition] F-u > delta-collision",
                      "penalty only in derived: [before-transition] |U - feature-u| > delta-gap",
                      "reward term only in printed: T = goal-t",
                      "reward phase: derived after-transition, printed always"}));
}

TEST(Notation, StrictAboutTyposAndStructure) {
  EXPECT_EQ(ParseError("if F-u > delta-collisoin, then penalty"),
            "line 1: not a condition of the paper's notation: 'F-u > delta-collisoin'");
  EXPECT_EQ(ParseError("if F-t > delta-zero, then penalty\nif S = goal-t, then reward"),
            "line 2: coordinate and goal/feature name different axes: 'S = goal-t'");
  EXPECT_NE(ParseError("else:\n  if S = goal-s, then reward").find("without"), std::string::npos);
  EXPECT_NE(ParseError("if S = goal-s"), "");
  EXPECT_NE(ParseError("if F+t > delta-collision, then penalty").find("not used by any rule"),
            std::string::npos);
  EXPECT_NE(ParseError("if NOT(AfterTransition):\n  if S = goal-s, then reward\n"
                       "if T = goal-t, then reward")
                .find("two phases"),
            std::string::npos);
}

}  // namespace
}  // namespace sa::skills

#include "skills/taxonomy.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "common/config.h"

namespace sa::skills {
namespace {

std::string ErrorOf(std::string_view name) {
  try {
    FindSkill(name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(States, TableHasTenStatesPerMotionWithDistinctCounts) {
  for (Motion motion : {Motion::kTranslation, Motion::kRotation}) {
    std::set<std::tuple<int, int, int>> counts;
    for (const ContactState& s : ContactStates()) {
      if (s.motion != motion) continue;
      EXPECT_EQ(s.dof.m + s.dof.d + s.dof.c, 3) << s.name;
      counts.insert({s.dof.m, s.dof.d, s.dof.c});
    }
    // Every split of three dimensions into (M, D, C) appears exactly once.
    EXPECT_EQ(counts.size(), 10u);
  }
  EXPECT_EQ(ContactStates().size(), 20u);
}

TEST(States, GroupsAndLookup) {
  EXPECT_EQ(FindState("pc2").group, "PC");
  EXPECT_EQ(FindState("PCN").group, "PC");
  EXPECT_EQ(FindState("OT2").group, "OT");
  EXPECT_EQ(FindState("OR").dof, (DofCounts{0, 1, 2}));
  EXPECT_EQ(FindState("RV").motion, Motion::kRotation);
  EXPECT_THROW(FindState("PC"), InputError);  // the group is not a state
}

TEST(Rules, EveryOrthogonalTransitionHasExactlyOneBRule) {
  const DState all[] = {DState::kMaintenance, DState::kDetachment, DState::kConstraint};
  std::set<RuleId> seen;
  for (DState from : all) {
    for (DState to : all) {
      const Rule* b = RuleFor(false, {from, to});
      ASSERT_NE(b, nullptr) << TransitionText({from, to});
      EXPECT_FALSE(b->along_motion);
      EXPECT_EQ(b->transition, (Transition{from, to}));
      seen.insert(b->id);
    }
  }
  EXPECT_EQ(seen.size(), 9u);
}

TEST(Rules, AlongTheMotionOnlyMMAndMDAndDM) {
  EXPECT_EQ(RuleFor(true, {DState::kMaintenance, DState::kMaintenance})->id, RuleId::kA1);
  EXPECT_EQ(RuleFor(true, {DState::kMaintenance, DState::kDetachment})->id, RuleId::kA2);
  EXPECT_EQ(RuleFor(true, {DState::kDetachment, DState::kMaintenance})->id, RuleId::kA3);
  EXPECT_EQ(RuleFor(true, {DState::kDetachment, DState::kDetachment}), nullptr);
  EXPECT_EQ(RuleFor(true, {DState::kMaintenance, DState::kConstraint}), nullptr);
  EXPECT_EQ(RuleFor(true, {DState::kConstraint, DState::kConstraint}), nullptr);
  EXPECT_EQ(RuleFor(true, {DState::kConstraint, DState::kMaintenance}), nullptr);
}

TEST(Rules, NamesAndOrder) {
  ASSERT_EQ(Rules().size(), static_cast<size_t>(kNumRules));
  for (int i = 0; i < kNumRules; ++i) EXPECT_EQ(static_cast<int>(Rules()[i].id), i);
  EXPECT_EQ(RuleName(RuleId::kB9), "B9");
  EXPECT_EQ(TransitionText({DState::kDetachment, DState::kMaintenance}), "D>M");
}

TEST(Catalog, EverySkillOfTheIssueIsPresent) {
  const std::vector<std::string> expected = {
      // Interstate (3.4, 3.5, appendix A).
      "PC-NC-a", "PC-NC-b", "NC-PC-a", "NC-PC-b", "TR-NC", "NC-TR", "TR-PC", "PC-TR", "PR-NC",
      "NC-PR", "PR-PC", "PC-PR", "PR-TR", "TR-PR", "PR-OT", "OT-PR", "OP-PR", "PR-OP", "OT-NC",
      "NC-OT", "OT-PC-a", "OT-PC-b", "PC-OT-a", "PC-OT-b", "OT-TR-a", "OT-TR-b", "TR-OT-a",
      "TR-OT-b",
      // Intrastate (3.6, appendix B) and PR-PR (4.3.2).
      "NC-NC", "PC1-PC1", "PC1-PC2", "PC2-PC1", "PC2-PC2", "PC2-PCN", "PCN-PC2", "TR-TR", "OT1-OT1",
      "OT1-OT2", "OT2-OT1", "PR-PR",
      // Rotational (3.7).
      "OR-RV", "RV-OR", "RV-RV"};
  std::vector<std::string> names;
  for (const Skill& s : Skills()) names.push_back(s.name);
  EXPECT_EQ(names, expected);
}

TEST(Catalog, CountsOfPreAndPostEqualFromAndToDStates) {
  std::vector<std::string> problems = CheckCatalog();
  EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST(Catalog, CheckSkillCatchesAWrongPreState) {
  Skill s = FindSkill("PC-NC-a");
  EXPECT_TRUE(CheckSkill(s).empty());
  s.pre = &FindState("TR");  // (2, 0, 1): but S is D>M, T and U are M>M -> (2, 1, 0)
  std::vector<std::string> problems = CheckSkill(s);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "PC-NC-a: pre-state TR (M=2, D=0, C=1) but the from d-states count (M=2, D=1, C=0)");
  s.post = &FindState("NR");
  EXPECT_EQ(CheckSkill(s).size(), 2u);  // mixes translation and rotation
}

TEST(Catalog, KindFollowsTheStateGroups) {
  EXPECT_EQ(FindSkill("PC1-PC2").kind, SkillKind::kIntrastate);
  EXPECT_EQ(FindSkill("OT2-OT1").kind, SkillKind::kIntrastate);
  EXPECT_EQ(FindSkill("RV-RV").kind, SkillKind::kIntrastate);
  EXPECT_EQ(FindSkill("OP-PR").kind, SkillKind::kInterstate);
  EXPECT_EQ(FindSkill("OR-RV").kind, SkillKind::kInterstate);
  int intrastate = 0;
  for (const Skill& s : Skills()) intrastate += s.kind == SkillKind::kIntrastate;
  EXPECT_EQ(intrastate, 13);  // 12 translational + RV-RV
}

TEST(Catalog, NeedsAreDerivedFromTheRules) {
  const Skill& nc_tr = FindSkill("NC-TR");
  EXPECT_TRUE(nc_tr.needs_vision);  // B9 (section 3.4.2: "visual information must be used")
  EXPECT_TRUE(nc_tr.needs_force);
  const Skill& bring = FindSkill("Bring");
  EXPECT_FALSE(bring.needs_force);
  EXPECT_FALSE(bring.needs_vision);
  EXPECT_FALSE(bring.needs_rl);
  EXPECT_TRUE(FindSkill("Pick").needs_force);  // F+s < delta-zero terminates it
  EXPECT_FALSE(FindSkill("Pick").needs_rl);
  EXPECT_FALSE(FindSkill("PC1-PC1").needs_vision);
  for (const Skill& s : Skills()) {
    bool vision = false;
    for (const Rule* r : s.rules) vision |= r->id == RuleId::kB4 || r->id == RuleId::kB9;
    EXPECT_EQ(s.needs_vision, vision) << s.name;
  }
}

TEST(Catalog, PolicySkillKeepsTheOrthogonalRules) {
  EXPECT_EQ(FindSkill("PC1-PC2").policy_skill, "PC1-PC1");
  EXPECT_EQ(FindSkill("PC2-PCN").policy_skill, "PC2-PC2");
  EXPECT_EQ(FindSkill("OT-TR-a").policy_skill, "TR-TR");
  EXPECT_EQ(FindSkill("OT1-OT2").policy_skill, "OT1-OT1");
  EXPECT_EQ(FindSkill("PC-NC-b").policy_skill, "");  // B5: the U d-state changes
  for (const Skill& s : Skills()) {
    if (s.policy_skill.empty()) continue;
    const Skill& base = FindSkill(s.policy_skill);
    EXPECT_EQ(base.kind, SkillKind::kIntrastate) << s.name;
    EXPECT_EQ(base.policy_skill, base.name) << s.name;
    EXPECT_EQ(base.motion(), s.motion()) << s.name;
  }
}

TEST(Lookup, NamesAndAliasesCaseInsensitive) {
  EXPECT_EQ(FindSkill("PR-PR").name, "PR-PR");
  EXPECT_EQ(FindSkill("PTG32").name, "PR-PR");
  EXPECT_EQ(FindSkill("drawer-adjust").name, "PR-PR");
  EXPECT_EQ(FindSkill("or-rv").name, "OR-RV");
  EXPECT_EQ(FindSkill("Door-open").name, "OR-RV");
  EXPECT_EQ(FindSkill("STG2").name, "PC1-PC1");
  EXPECT_EQ(FindSkill("Place").name, "NC-PC-a");
}

TEST(Lookup, UnknownAndAmbiguousNamesAreInputErrors) {
  EXPECT_EQ(ErrorOf("PC-NC"), "skill 'PC-NC' is ambiguous: PC-NC-a, PC-NC-b");
  std::string e = ErrorOf("XX-YY");
  EXPECT_NE(e.find("unknown skill 'XX-YY'"), std::string::npos) << e;
  EXPECT_NE(ErrorOf(""), "");
}

}  // namespace
}  // namespace sa::skills

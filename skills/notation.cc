#include "skills/notation.h"

#include <algorithm>
#include <cctype>
#include <regex>
#include <tuple>

namespace sa::skills {
namespace {

auto Key(const Atom& a) { return std::make_tuple(a.axis, a.predicate); }
auto Key(const PenaltyTerm& t) { return std::make_tuple(t.atom.axis, t.atom.predicate, t.phase); }

template <typename T>
void Canonicalize(std::vector<T>& v) {
  std::sort(v.begin(), v.end(), [](const T& a, const T& b) { return Key(a) < Key(b); });
  v.erase(std::unique(v.begin(), v.end(), [](const T& a, const T& b) { return Key(a) == Key(b); }),
          v.end());
}

void Canonicalize(RewardSpec& spec) {
  Canonicalize(spec.penalties);
  Canonicalize(spec.reward);
  if (spec.reward.empty()) spec.reward_phase = Phase::kAlways;
}

std::string Trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

Axis AxisOf(char c) {
  switch (std::tolower(static_cast<unsigned char>(c))) {
    case 's':
      return Axis::kS;
    case 't':
      return Axis::kT;
    default:
      return Axis::kU;
  }
}

// One condition of a printed statement.
Atom ParseAtom(const std::string& text, int line) {
  static const std::regex force(R"(F([-+])([stu]) ([<>]) delta-(zero|collision))");
  static const std::regex goal(R"(([STU]) = goal-([stu]))");
  static const std::regex gap(R"(\|([STU]) ?- ?feature-([stu])\| > delta-gap)");
  std::smatch m;
  auto fail = [&](const std::string& why) -> Atom {
    throw InputError("line " + std::to_string(line) + ": " + why + ": '" + text + "'");
  };
  if (std::regex_match(text, m, force)) {
    const bool minus = m[1] == "-", below = m[3] == "<", zero = m[4] == "zero";
    const Axis axis = AxisOf(m[2].str()[0]);
    if (minus && !below && !zero) return {Predicate::kDragAboveCollision, axis};
    if (minus && below && zero) return {Predicate::kDragBelowZero, axis};
    if (minus && !below && zero) return {Predicate::kDragAboveZero, axis};
    if (!minus && below && zero) return {Predicate::kDragAlongBelowZero, axis};
    return fail("condition not used by any rule");
  }
  if (std::regex_match(text, m, goal) || std::regex_match(text, m, gap)) {
    if (std::tolower(static_cast<unsigned char>(m[1].str()[0])) != m[2].str()[0]) {
      return fail("coordinate and goal/feature name different axes");
    }
    const bool is_goal = text.find("goal") != std::string::npos;
    return {is_goal ? Predicate::kAtGoal : Predicate::kFeatureGap, AxisOf(m[2].str()[0])};
  }
  return fail("not a condition of the paper's notation");
}

// Splits "a AND b and c" on AND (either case).
std::vector<std::string> SplitAnd(const std::string& conds) {
  static const std::regex sep(R"(\s+(AND|and)\s+)");
  std::vector<std::string> out;
  for (std::sregex_token_iterator it(conds.begin(), conds.end(), sep, -1), end; it != end; ++it) {
    out.push_back(Trim(it->str()));
  }
  return out;
}

// A statement: its first line's indentation, line number and text with continuations joined.
struct Statement {
  int indent;
  int line;
  std::string text;
};

std::vector<Statement> Statements(std::string_view text) {
  std::vector<Statement> out;
  int line_no = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view raw = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    std::string line = Trim(raw);
    if (line.empty()) continue;
    int indent = static_cast<int>(raw.find_first_not_of(" \t"));
    static const std::regex label(R"(^[AB][1-9]:\s*)");
    line = std::regex_replace(line, label, "");
    const bool starts = line.starts_with("if ") || line == "else:" || line.starts_with("Reward ");
    if (starts || out.empty()) {
      out.push_back({indent, line_no, line});
    } else {
      out.back().text += " " + line;
    }
  }
  return out;
}

struct ParseState {
  RewardSpec spec;
  bool reward_seen = false;
  int block_indent = -1;  // indentation of an open "if NOT(AfterTransition):" block
  Phase block_phase = Phase::kAlways;
};

void ParseIf(const Statement& st, ParseState& ps) {
  static const std::regex stmt(R"(^if (.*?),?\s+(then\s+)?(penalty|reward)\.?$)");
  std::smatch m;
  if (!std::regex_match(st.text, m, stmt)) {
    throw InputError("line " + std::to_string(st.line) +
                     ": expected 'if <conditions>, then "
                     "penalty|reward': '" +
                     st.text + "'");
  }
  Phase phase = ps.block_phase;
  std::vector<Atom> atoms;
  for (const std::string& cond : SplitAnd(m[1].str())) {
    if (cond == "NOT(AfterTransition)") {
      phase = Phase::kBeforeTransition;
    } else if (cond == "AfterTransition") {
      phase = Phase::kAfterTransition;
    } else {
      atoms.push_back(ParseAtom(cond, st.line));
    }
  }
  if (m[3] == "penalty") {
    if (atoms.size() != 1) {
      throw InputError("line " + std::to_string(st.line) + ": a penalty has one condition");
    }
    ps.spec.penalties.push_back({phase, atoms[0]});
    return;
  }
  if (ps.reward_seen && ps.spec.reward_phase != phase) {
    throw InputError("line " + std::to_string(st.line) + ": reward conditions in two phases");
  }
  ps.reward_seen = true;
  ps.spec.reward_phase = phase;
  ps.spec.reward.insert(ps.spec.reward.end(), atoms.begin(), atoms.end());
}

std::string Join(const std::vector<Atom>& atoms) {
  std::string out;
  for (const Atom& a : atoms) out += (out.empty() ? "" : " AND ") + AtomText(a);
  return out;
}

std::string PenaltyLine(std::string_view indent, Atom a) {
  return std::string(indent) + "if " + AtomText(a) + ", then penalty\n";
}

std::string FormatSpec(const RewardSpec& spec, std::string_view indent) {
  std::string out, before, after;
  const std::string in2 = std::string(indent) + "  ";
  for (const PenaltyTerm& p : spec.penalties) {
    if (p.phase == Phase::kAlways) out += PenaltyLine(indent, p.atom);
    if (p.phase == Phase::kBeforeTransition) before += PenaltyLine(in2, p.atom);
    if (p.phase == Phase::kAfterTransition) after += PenaltyLine(in2, p.atom);
  }
  const std::string reward =
      spec.reward.empty() ? "" : "if " + Join(spec.reward) + ", then reward\n";
  const bool gated = spec.reward_phase == Phase::kAfterTransition;
  if (!before.empty() || !after.empty() || gated) {
    out += std::string(indent) + "if NOT(AfterTransition):\n" + before;
    out += std::string(indent) + "else:\n" + after + (gated ? in2 + reward : "");
    if (!gated && !reward.empty()) out += std::string(indent) + reward;
  } else if (!reward.empty()) {
    out += std::string(indent) + reward;
  }
  return out;
}

}  // namespace

std::string AtomText(Atom atom) {
  char buf[48];
  FormatAtom(atom, buf, sizeof(buf));
  return buf;
}

std::string_view PhaseName(Phase phase) {
  switch (phase) {
    case Phase::kAlways:
      return "always";
    case Phase::kBeforeTransition:
      return "before-transition";
    case Phase::kAfterTransition:
      return "after-transition";
  }
  return "?";
}

RewardSpec SpecOf(const RewardProgram& program) {
  RewardSpec spec;
  spec.penalties.assign(program.penalties.begin(),
                        program.penalties.begin() + program.num_penalties);
  spec.reward.assign(program.reward.begin(), program.reward.begin() + program.num_reward);
  spec.reward_phase = program.reward_phase;
  Canonicalize(spec);
  return spec;
}

RewardSpec SpecOf(const Rule& rule, Axis axis) {
  RewardSpec spec;
  for (const Clause& c : rule.clauses) {
    const Atom atom{c.atom.predicate, axis};
    if (c.effect == Effect::kPenalty) {
      spec.penalties.push_back({c.phase, atom});
    } else {
      spec.reward.push_back(atom);
      spec.reward_phase = c.phase;
    }
  }
  Canonicalize(spec);
  return spec;
}

RewardSpec ParseReward(std::string_view text) {
  ParseState ps;
  for (const Statement& st : Statements(text)) {
    if (ps.block_indent >= 0 && st.indent <= ps.block_indent && st.text != "else:") {
      ps.block_indent = -1;
      ps.block_phase = Phase::kAlways;
    }
    if (st.text.starts_with("Reward ")) continue;  // the heading, e.g. "Reward PC-NC-b"
    if (st.text == "if NOT(AfterTransition):") {
      ps.block_indent = st.indent;
      ps.block_phase = Phase::kBeforeTransition;
    } else if (st.text == "else:") {
      if (ps.block_indent < 0 || ps.block_phase != Phase::kBeforeTransition) {
        throw InputError("line " + std::to_string(st.line) +
                         ": 'else:' without "
                         "'if NOT(AfterTransition):'");
      }
      ps.block_phase = Phase::kAfterTransition;
    } else {
      ParseIf(st, ps);
    }
  }
  Canonicalize(ps.spec);
  return ps.spec;
}

std::vector<std::string> Diff(const RewardSpec& derived, const RewardSpec& printed) {
  std::vector<std::string> out;
  auto penalty_text = [](const PenaltyTerm& p) {
    std::string text(1, '[');  // (not "[" + std::string: GCC 12 -Wrestrict false positive)
    text.append(PhaseName(p.phase)).append("] ").append(AtomText(p.atom));
    return text;
  };
  auto missing = [&](const auto& from, const auto& in, const std::string& what, auto text) {
    for (const auto& x : from) {
      bool found =
          std::any_of(in.begin(), in.end(), [&](const auto& y) { return Key(x) == Key(y); });
      if (!found) out.push_back(what + text(x));
    }
  };
  missing(derived.penalties, printed.penalties, "penalty only in derived: ", penalty_text);
  missing(printed.penalties, derived.penalties, "penalty only in printed: ", penalty_text);
  missing(derived.reward, printed.reward, "reward term only in derived: ", AtomText);
  missing(printed.reward, derived.reward, "reward term only in printed: ", AtomText);
  if (derived.reward_phase != printed.reward_phase) {
    out.push_back("reward phase: derived " + std::string(PhaseName(derived.reward_phase)) +
                  ", printed " + std::string(PhaseName(printed.reward_phase)));
  }
  return out;
}

std::string FormatProgram(const RewardProgram& program, std::string_view indent) {
  // Keep the program's own order (S, T, U) rather than the canonical sort.
  RewardSpec spec;
  spec.penalties.assign(program.penalties.begin(),
                        program.penalties.begin() + program.num_penalties);
  spec.reward.assign(program.reward.begin(), program.reward.begin() + program.num_reward);
  spec.reward_phase = program.reward_phase;
  return FormatSpec(spec, indent);
}

std::string FormatRule(const Rule& rule, Axis axis, std::string_view indent) {
  RewardSpec spec;
  for (const Clause& c : rule.clauses) {
    const Atom atom{c.atom.predicate, axis};
    if (c.effect == Effect::kPenalty) spec.penalties.push_back({c.phase, atom});
    if (c.effect == Effect::kReward) {
      spec.reward.push_back(atom);
      spec.reward_phase = c.phase;
    }
  }
  return FormatSpec(spec, indent);
}

}  // namespace sa::skills

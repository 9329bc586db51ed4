#include "cli/options_common.h"

#include <iostream>
#include <map>

namespace sa::cli {

namespace {

std::map<const CLI::Option*, NumberRange>& Ranges() {
  static std::map<const CLI::Option*, NumberRange> ranges;
  return ranges;
}

/// CLI11's type name of an option holding a number (of a list: its items' type), before any
/// validator's description ("INT:[1, 1024]").
bool IsNumeric(const CLI::Option& option) {
  const std::string type = option.get_type_name();
  const std::string base = type.substr(0, type.find(':'));
  return base == "INT" || base == "UINT" || base == "FLOAT";
}

std::vector<const CLI::App*> CommandsBelow(const CLI::App& app) {
  std::vector<const CLI::App*> out;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    out.push_back(sub);
    for (const CLI::App* below : CommandsBelow(*sub)) out.push_back(below);
  }
  return out;
}

std::vector<const CLI::Option*> OptionsOf(const CLI::App& cmd) {
  return cmd.get_options([](const CLI::Option*) { return true; });
}

std::string OptionName(const CLI::Option& option) {
  return option.get_name(/*positional=*/false, /*all_options=*/false);
}

}  // namespace

namespace internal {
void RegisterRange(const CLI::Option* option, NumberRange range) {
  Ranges()[option] = std::move(range);
}
}  // namespace internal

std::string CommandPath(const CLI::App& cmd) {
  if (cmd.get_parent() == nullptr) return "";
  const std::string parent = CommandPath(*cmd.get_parent());
  return parent.empty() ? cmd.get_name() : parent + " " + cmd.get_name();
}

std::vector<std::string> UndeclaredNumericOptions(const CLI::App& app) {
  std::vector<std::string> out;
  for (const CLI::App* cmd : CommandsBelow(app))
    for (const CLI::Option* option : OptionsOf(*cmd))
      if (IsNumeric(*option) && Ranges().count(option) == 0)
        out.push_back(CommandPath(*cmd) + " " + OptionName(*option));
  return out;
}

Json CommandsJson(const CLI::App& app) {
  Json commands = Json::MakeArray();
  for (const CLI::App* cmd : CommandsBelow(app)) {
    Json c = Json::MakeObject();
    c["command"] = CommandPath(*cmd);
    c["json"] = false;
    Json required = Json::MakeArray();
    Json numeric = Json::MakeArray();
    for (const CLI::Option* option : OptionsOf(*cmd)) {
      if (option->check_lname("json")) c["json"] = true;
      if (option->get_required()) required.Push(OptionName(*option));
      const auto range = Ranges().find(option);
      if (range == Ranges().end()) continue;
      Json n = Json::MakeObject();
      n["flag"] = OptionName(*option);
      n["lo"] = range->second.lo;
      n["hi"] = range->second.hi;
      n["integer"] = range->second.integer;
      n["list"] = range->second.list;
      numeric.Push(n);
    }
    c["required"] = required;
    c["numeric"] = numeric;
    commands.Push(c);
  }
  return commands;
}

std::FILE* HumanFile(const std::string& json) { return json == "-" ? stderr : stdout; }

std::ostream& HumanOut(const std::string& json) { return json == "-" ? std::cerr : std::cout; }

}  // namespace sa::cli

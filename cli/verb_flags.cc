// `skillagent flags [--json FILE|-]` (hidden): every command with its required options and its
// numeric options' declared ranges, for the tests that try each flag (tests/cli/).
#include <cstdio>

#include "cli/verb.h"
#include "common/json.h"

namespace sa::cli {
namespace {

void PrintCommands(const Json& commands, std::FILE* out) {
  for (const Json& c : commands.elements()) {
    for (const Json& n : c.at("numeric").elements())
      std::fprintf(out, "%s %s [%s, %s]%s%s\n", c.at("command").AsString().c_str(),
                   n.at("flag").AsString().c_str(), n.at("lo").Dump(-1).c_str(),
                   n.at("hi").Dump(-1).c_str(), n.at("integer").AsBool() ? " integer" : "",
                   n.at("list").AsBool() ? " list" : "");
  }
}

void SetupFlags(CLI::App& app) {
  auto json = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("flags", "List every command's numeric flags and their ranges");
  cmd->group("");  // hidden: for tests
  cmd->add_option("--json", *json, "Write the list as JSON to FILE ('-' for stdout)");
  const CLI::App* root = &app;
  cmd->callback([root, json] {
    const Json commands = CommandsJson(*root);
    PrintCommands(commands, HumanFile(*json));
    if (!json->empty()) WriteJson(*json, commands);
  });
}

}  // namespace
}  // namespace sa::cli

SA_REGISTER_VERB("flags", sa::cli::SetupFlags);

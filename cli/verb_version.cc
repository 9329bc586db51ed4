// `skillagent version`: the version and the versions of the libraries it links.
#include <mujoco/mujoco.h>

#include <iostream>

#include "cli/verb.h"

namespace {
void SetupVersion(CLI::App& app) {
  auto* cmd = app.add_subcommand("version", "Print the versions of skillagent and MuJoCo");
  cmd->callback([] {
    std::cout << "skillagent 0.1.0, MuJoCo " << mj_versionString() << "\n";
  });
}
}  // namespace
SA_REGISTER_VERB("version", SetupVersion);

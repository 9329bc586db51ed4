// `skillagent version`: the version and the versions of the libraries it links.
#include <mujoco/mujoco.h>

#include <iostream>

#include "cli/verb.h"
#include "sa_version.h"

namespace {
void SetupVersion(CLI::App& app) {
  auto* cmd = app.add_subcommand("version", "Print the versions of skillagent and MuJoCo");
  cmd->callback([] {
    std::cout << "skillagent " SA_VERSION ", MuJoCo " << mj_versionString() << "\n";
  });
}
}  // namespace
SA_REGISTER_VERB("version", SetupVersion);

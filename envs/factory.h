// Creating environments from their YAML config (configs/envs/*.yaml).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "envs/env.h"

namespace sa::envs {

/// Creates `n` independent environments from an env config file. The config is parsed strictly
/// once (InputError naming file:line:key on bad input); the MJCF is compiled once and copied.
std::vector<std::unique_ptr<Env>> MakeEnvs(const std::string& config_path, int n);

}  // namespace sa::envs

#include "envs/env_config.h"

namespace sa::envs {

/// Creates `n` environments from an already parsed (and possibly modified) config.
std::vector<std::unique_ptr<Env>> MakeEnvs(const EnvConfig& config, int n);

}  // namespace sa::envs

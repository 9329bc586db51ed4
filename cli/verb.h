// Verb registry of the `skillagent` command. Each verb lives in its own cli/verb_<name>.cc and
// registers itself with SA_REGISTER_VERB, so adding a verb never edits a shared file.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "cli/options_common.h"

namespace sa::cli {

/// Adds the verb's subcommand to `app` (the top-level app, or the parent subcommand for a nested
/// verb registered as "parent child", e.g. "bench env"). The subcommand's callback does the work and may throw
/// sa::InputError (exit 2) or sa::JobFailed (exit 1).
using VerbSetup = std::function<void(CLI::App& app)>;

struct Verb {
  std::string name;
  VerbSetup setup;
};

std::vector<Verb>& VerbRegistry();

struct VerbRegistrar {
  VerbRegistrar(std::string name, VerbSetup setup) {
    VerbRegistry().push_back({std::move(name), std::move(setup)});
  }
};

}  // namespace sa::cli

#define SA_VERB_CONCAT_(a, b) a##b
#define SA_VERB_CONCAT(a, b) SA_VERB_CONCAT_(a, b)
#define SA_REGISTER_VERB(name, fn) \
  static const ::sa::cli::VerbRegistrar SA_VERB_CONCAT(sa_verb_registrar_, __COUNTER__)(name, fn)

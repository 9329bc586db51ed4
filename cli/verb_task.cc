// `skillagent task check --task FILE [--json F]`: loads a task model (docs/task-models.md),
// checks its parameters and its skill sequence against the taxonomy, and prints one line per task.
// Exit 2 with the loader's message (file:line:column and the key) on bad input.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include "cli/verb.h"
#include "common/config.h"
#include "common/json.h"
#include "executor/task_model.h"

namespace {

struct TaskArgs {
  std::string task;
  std::string json;
};

void RunCheck(const TaskArgs& a) {
  const sa::executor::TaskModel m = sa::executor::LoadTaskModel(a.task);
  if (!std::filesystem::exists(m.scene))
    throw sa::InputError(m.scene_where + ": key 'scene': scene file not found: " + m.scene);
  std::ostream& human = sa::cli::HumanOut(a.json);
  human << m.name << ": " << m.tasks.size() << " tasks, scene " << m.scene << "\n";
  for (const auto& t : m.tasks) {
    human << "  " << std::setw(2) << t.index << "  " << std::left << std::setw(8) << t.skill
          << std::right;
    if (t.written != t.skill) human << " (" << t.written << ")";
    human << "  " << t.where;
    if (!t.object.empty()) human << "  object=" << t.object;
    const std::string params = sa::executor::TaskParameterText(t);
    if (!params.empty()) human << "  " << params;
    human << "\n";
  }
  if (!a.json.empty()) sa::WriteJson(a.json, sa::executor::TaskModelJson(m));
}

void SetupTask(CLI::App& app) {
  auto* task = app.add_subcommand("task", "Task models: hardware-independent skill sequences");
  task->require_subcommand(1);
  auto args = std::make_shared<TaskArgs>();
  auto* check = task->add_subcommand(
      "check", "Load a task model, check its parameters and skill sequence, print its tasks");
  check->add_option("--task", args->task, "Task model, e.g. configs/tasks/drawer.yaml")->required();
  check->add_option("--json", args->json, "Write the resolved task model as JSON to FILE ('-' for stdout)");
  check->callback([args] { RunCheck(*args); });
}

}  // namespace
SA_REGISTER_VERB("task", SetupTask);

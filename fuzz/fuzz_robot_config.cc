// The robot config reader (robots/robot.h, Robot::FromYaml): name, MJCF, frames, posture,
// joints, IK and execution settings, checked against the robot's model; configs/robots/*.yaml
// seeds. Loading an MJCF takes tens of milliseconds, so this target keeps each parsed model and
// hands the loader a copy (mj_copyModel) when the same path comes again: the harness defines
// mj_loadXML, which the statically linked loader calls, and forwards new paths to MuJoCo's.
#include <dlfcn.h>
#include <mujoco/mujoco.h>

#include <map>
#include <string>

#include "fuzz/fuzz_util.h"
#include "robots/robot.h"

extern "C" mjModel* mj_loadXML(const char* filename, const mjVFS* vfs, char* error,
                               int error_sz) {
  using LoadXml = mjModel* (*)(const char*, const mjVFS*, char*, int);
  static const LoadXml real = reinterpret_cast<LoadXml>(dlsym(RTLD_NEXT, "mj_loadXML"));
  static std::map<std::string, mjModel*>* cache = new std::map<std::string, mjModel*>();
  if (vfs != nullptr || filename == nullptr) return real(filename, vfs, error, error_sz);
  auto it = cache->find(filename);
  if (it == cache->end()) {
    mjModel* m = real(filename, vfs, error, error_sz);
    if (m == nullptr) return nullptr;
    it = cache->emplace(filename, m).first;
  }
  return mj_copyModel(nullptr, it->second);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sa::fuzz::RefuseOnlyAsInputError([&] {
    sa::robots::Robot::FromYaml(sa::fuzz::AsString(data, size),
                                sa::fuzz::SourcePath("configs/robots/fuzz_input.yaml"));
  });
  return 0;
}

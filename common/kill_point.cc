#include "common/kill_point.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <string>

namespace sa {

namespace {
struct KillSpec {
  bool armed = false;
  std::string name;  // empty: count every point
  long at = 0;       // 1-based pass at which to die
};

const KillSpec& Spec() {
  static const KillSpec spec = [] {
    KillSpec s;
    const char* v = std::getenv("SA_KILL_AT");
    if (!v || !*v) return s;
    std::string text = v;
    const size_t at = text.rfind('@');
    char* end = nullptr;
    if (at == std::string::npos) {
      const long n = std::strtol(text.c_str(), &end, 10);
      if (end && *end == '\0' && n > 0) {
        s.at = n;
      } else {
        s.name = text;
        s.at = 1;
      }
    } else {
      s.name = text.substr(0, at);
      s.at = std::strtol(text.c_str() + at + 1, &end, 10);
    }
    s.armed = s.at > 0;
    return s;
  }();
  return spec;
}
}  // namespace

bool KillPointsArmed() { return Spec().armed; }

void KillPoint(const char* name) {
  const KillSpec& spec = Spec();
  if (!spec.armed) return;
  static std::mutex mu;
  static long passes = 0;
  static std::map<std::string, long> named;
  std::lock_guard<std::mutex> lock(mu);
  const long pass = spec.name.empty() ? ++passes : (spec.name == name ? ++named[name] : 0);
  if (pass != spec.at) return;
  char line[256];
  const int n = std::snprintf(line, sizeof line, "kill point %ld: %s\n", pass, name);
  if (n > 0) (void)!::write(2, line, static_cast<size_t>(std::min(n, int(sizeof line) - 1)));
  ::raise(SIGKILL);
}

}  // namespace sa

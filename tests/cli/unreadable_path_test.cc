// Every way a path can be unreadable -- missing, a dangling symbolic link, a loop of symbolic
// links, no permission, not a regular file (a directory) -- is exit 2 with a message naming the
// path and the reason, for every file option: configs (--env, train's config, the sweep file),
// policies (--policy), checkpoints (eval --checkpoint, export's input), task files (--task) and
// robot files (--robot).
//
// "No permission": root reads any file whatever its mode, so as root the command runs as the
// unprivileged user 65534 (setpriv), the files in a mkdtemp folder under /tmp it can enter.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/cli/cli_fixture.h"

namespace {

using namespace sa::cli_test;

const std::string kEnv = kSrc + "/configs/envs/pr_pr.yaml";
const std::string kRobot = kSrc + "/configs/robots/fetch.yaml";
const std::string kTask = kSrc + "/configs/tasks/drawer.yaml";

// Each file option as a command with {path} where the path goes (the other inputs readable) and
// {out} for an output it never gets to write.
struct FileOption {
  std::string name, command;
};
const std::vector<FileOption> kFileOptions = {
    {"train config", "train {path} --out {out} --quiet"},
    {"eval --env", "eval --env {path} --episodes 1"},
    {"tune --env", "tune --env {path} --episodes 1"},
    {"bench env --env", "bench env --env {path} --steps 1 --repeats 1"},
    {"sweep file", "sweep {path} --out {out}"},
    {"eval --policy", "eval --env " + kEnv + " --episodes 1 --policy {path}"},
    {"bench policy --policy", "bench policy --policy {path} --calls 100 --repeats 1"},
    {"eval --checkpoint", "eval --env " + kEnv + " --episodes 1 --checkpoint {path}"},
    {"export input", "export {path} -o {out}.h5"},
    {"run --task", "run --task {path} --robot " + kRobot + " --agents classical --trials 1"},
    {"task check --task", "task check --task {path}"},
    {"run --robot", "run --task " + kTask + " --robot {path} --agents classical --trials 1"},
    {"robot info --robot", "robot info --robot {path}"},
    {"bench ik --robot", "bench ik --robot {path} --samples 1"},
};

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

class UnreadablePath : public CliFixture {
 protected:
  UnreadablePath() : CliFixture("cli_unreadable_path", 30) {}

  // The paths live in a folder of mode 0755 under /tmp, which the unprivileged user can enter.
  void SetUp() override {
    CliFixture::SetUp();
    char name[] = "/tmp/sa_unreadable_XXXXXX";
    ASSERT_NE(::mkdtemp(name), nullptr);
    tmp_ = name;
    ASSERT_EQ(::chmod(name, 0755), 0);
  }
  void TearDown() override {
    fs::remove_all(tmp_);
    CliFixture::TearDown();
  }

  // Runs each file option with `path`: exit 2, the path named and one of `reasons` given.
  void ExpectEachRefused(const std::string& path, const std::vector<std::string>& reasons,
                         const std::string& as_user = "") {
    for (const FileOption& o : kFileOptions) {
      const std::string out = (fs::path(tmp_) / "out").string();
      const std::string args = Replace(Replace(o.command, "{out}", out), "{path}", path);
      const Result r = Cli(args, as_user);
      EXPECT_EQ(r.code, 2) << o.name << ": skillagent " << args << "\n" << r.err;
      EXPECT_NE(r.err.find(path), std::string::npos)
          << o.name << ": the message does not name " << path << ":\n"
          << r.err;
      bool reason_given = false;
      for (const std::string& reason : reasons)
        reason_given = reason_given || r.err.find(reason) != std::string::npos;
      EXPECT_TRUE(reason_given) << o.name << ": no reason in:\n" << r.err;
    }
  }

  std::string tmp_;
};

TEST_F(UnreadablePath, MissingFile) {
  ExpectEachRefused(tmp_ + "/missing.yaml",
                    {"No such file or directory", "no such checkpoint or run"});
}

TEST_F(UnreadablePath, DanglingSymlink) {
  const std::string link = tmp_ + "/dangling.yaml";
  fs::create_symlink(tmp_ + "/nowhere.yaml", link);
  ExpectEachRefused(link, {"a dangling symbolic link to '" + tmp_ + "/nowhere.yaml'"});
}

TEST_F(UnreadablePath, SymlinkLoop) {
  const std::string a = tmp_ + "/loop_a.yaml", b = tmp_ + "/loop_b.yaml";
  fs::create_symlink(b, a);
  fs::create_symlink(a, b);
  ExpectEachRefused(a, {"Too many levels of symbolic links"});
}

TEST_F(UnreadablePath, Directory) {
  const std::string dir = tmp_ + "/a_folder";
  fs::create_directories(dir);
  // A directory given as a checkpoint is a run folder: refused for its missing checkpoints.
  ExpectEachRefused(dir, {"is a directory, not a", "run folder has no checkpoints/best.ckpt"});
}

TEST_F(UnreadablePath, NoPermission) {
  const std::string file = tmp_ + "/secret.yaml";
  std::ofstream(file) << "name: secret\n";
  ASSERT_EQ(::chmod(file.c_str(), 0), 0);
  std::string as_user;
  if (::geteuid() == 0) {
    ASSERT_EQ(std::system("setpriv --version >/dev/null 2>&1"), 0)
        << "setpriv (util-linux) is needed to run as an unprivileged user";
    as_user = "setpriv --reuid=65534 --regid=65534 --clear-groups";
  }
  ExpectEachRefused(file, {"Permission denied"}, as_user);

  // A run folder the user cannot search: its checkpoint is named.
  const std::string run = tmp_ + "/locked_run";
  fs::create_directories(run + "/checkpoints");
  ASSERT_EQ(::chmod(run.c_str(), 0), 0);
  for (const std::string& args : {"eval --env " + kEnv + " --episodes 1 --checkpoint " + run,
                                  "export " + run + " -o " + tmp_ + "/p.h5"}) {
    const Result r = Cli(args, as_user);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_NE(
        r.err.find(run + "/checkpoints/best.ckpt: cannot open checkpoint (Permission denied)"),
        std::string::npos)
        << r.err;
  }
  ASSERT_EQ(::chmod(run.c_str(), 0755), 0);  // for TearDown's remove_all
}

}  // namespace

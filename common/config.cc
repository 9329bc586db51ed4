#include "common/config.h"

#include "common/kill_point.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

namespace sa {

std::string Where(const std::string& file, const YAML::Node& node) {
  if (!node.IsDefined() || node.Mark().is_null()) return file;
  return file + ":" + std::to_string(node.Mark().line + 1) + ":" +
         std::to_string(node.Mark().column + 1);
}

std::string KeyName(const std::string& file, const YAML::Node& key, const std::string& path) {
  if (!key.IsScalar())
    throw InputError(Where(file, key) + ": a key" +
                     (path.empty() ? std::string() : " under '" + path + "'") +
                     " is a list or mapping; keys are plain names");
  return key.Scalar();
}

namespace {
const char* FileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

struct FdCloser {
  int fd;
  ~FdCloser() { ::close(fd); }
};

/// Why open(2) failed with `err`; a symbolic link to nothing is named as one, with its target.
std::string OpenFailureReason(const std::string& path, int err) {
  if (err == ENOENT) {
    char target[4096];
    const ssize_t n = ::readlink(path.c_str(), target, sizeof target);
    if (n >= 0)
      return "a dangling symbolic link to '" + std::string(target, static_cast<size_t>(n)) + "'";
  }
  return std::strerror(err);
}
}  // namespace

std::string ReadFile(const std::string& path, const std::string& what, size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; its type is refused before any read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0)
    throw InputError(path + ": cannot open " + what + " (" + OpenFailureReason(path, errno) + ")");
  FdCloser closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0)
    throw InputError(path + ": cannot read " + what + " (" + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode))
    throw InputError(path + ": is " + FileKind(st.st_mode) + ", not a " + what);
  auto too_large = [&](uint64_t size) {
    return InputError(path + ": too large for a " + what + " (" + std::to_string(size) +
                      " bytes; at most " + std::to_string(max_bytes) + ")");
  };
  if (static_cast<uint64_t>(st.st_size) > max_bytes) throw too_large(st.st_size);
  std::string out;
  out.reserve(static_cast<size_t>(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path + ": cannot read " + what + " (" + std::strerror(errno) + ")");
    }
    if (n == 0) break;
    // The file may grow while read: the bound holds for the bytes read, not only the size seen.
    if (out.size() + static_cast<size_t>(n) > max_bytes) throw too_large(out.size() + n);
    out.append(buf, static_cast<size_t>(n));
  }
  return out;
}

namespace {
std::string Reason(int err) { return std::strerror(err); }

// Writes all of `data` to `fd` (a short write is retried; EINTR is not an error).
bool WriteAll(int fd, const char* data, size_t size) {
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (n == 0) {
      errno = EIO;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

// fsync of a folder makes a rename in it durable. Filesystems that cannot sync a folder say
// EINVAL (or EROFS on a read-only one, where nothing was renamed): not a failed write.
void SyncFolder(const std::string& dir, const std::string& path) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw JobFailed(path + ": cannot open its folder to sync it (" + Reason(errno) + ")");
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0 && err != EINVAL && err != EROFS)
    throw JobFailed(path + ": cannot sync its folder " + dir + " (" + Reason(err) + ")");
}

constexpr char kTemporaryTag[] = ".tmp-";
}  // namespace

bool IsAtomicWriteTemporary(const std::string& name) {
  const size_t tag = name.rfind(kTemporaryTag);
  return name.size() > 1 && name[0] == '.' && tag != std::string::npos && tag > 1 &&
         name.size() == tag + std::strlen(kTemporaryTag) + 6;
}

int RemoveAtomicWriteTemporaries(const std::string& dir) {
  namespace fs = std::filesystem;
  int removed = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec) || !IsAtomicWriteTemporary(e.path().filename().string())) continue;
    if (fs::remove(e.path(), ec)) ++removed;
  }
  return removed;
}

std::string WriteTarget(const std::string& requested) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::symlink_status(requested, ec).type() != fs::file_type::symlink) return requested;
  const std::string path = fs::weakly_canonical(requested, ec).string();
  if (ec) throw JobFailed(requested + ": cannot resolve the symlink (" + ec.message() + ")");
  return path;
}

void WriteFileAtomic(const std::string& requested, const std::string& content) {
  namespace fs = std::filesystem;
  // A symlink stays a link: its target is what gets written (rename would replace the link).
  const std::string path = WriteTarget(requested);
  const fs::path target(path);
  const std::string dir =
      target.parent_path().empty() ? std::string(".") : target.parent_path().string();
  std::string name = ".";  // appended piecewise: GCC 12 warns (-Wrestrict) on "." + string
  name += target.filename().string();
  name += kTemporaryTag;
  name += "XXXXXX";
  std::string tmp = (fs::path(dir) / name).string();
  const int fd = ::mkostemp(tmp.data(), O_CLOEXEC);
  if (fd < 0)
    throw JobFailed(path + ": cannot write (creating a temporary file in " + dir + ": " +
                    Reason(errno) + ")");
  // From here on a failure removes the temporary file; the old `path` is untouched.
  auto fail = [&](const std::string& what, int err, bool close_fd) -> JobFailed {
    if (close_fd) ::close(fd);
    ::unlink(tmp.c_str());
    return JobFailed(path + ": " + what + " (" + Reason(err) + ")");
  };
  // mkstemp makes 0600; a config or run file is 0644 (an existing file keeps its mode).
  struct stat old {};
  const mode_t mode = ::stat(path.c_str(), &old) == 0 ? (old.st_mode & 07777) : 0644;
  if (::fchmod(fd, mode) != 0) throw fail("cannot set the mode of the new file", errno, true);
  if (!WriteAll(fd, content.data(), content.size())) throw fail("write failed", errno, true);
  KillPoint("write:written");
  if (::fsync(fd) != 0) throw fail("fsync failed", errno, true);
  if (::close(fd) != 0) throw fail("close failed", errno, false);
  KillPoint("write:synced");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw fail("rename failed", errno, false);
  KillPoint("write:renamed");
  SyncFolder(dir, path);
}

void AppendToFile(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw JobFailed(path + ": cannot append (" + Reason(errno) + ")");
  auto fail = [&](const std::string& what, int err, bool close_fd) -> JobFailed {
    if (close_fd) ::close(fd);
    return JobFailed(path + ": " + what + " (" + Reason(err) + ")");
  };
  // Under a kill test the line goes in two writes with a kill point between them: the torn
  // last line a crash can leave, which a resumed run must drop.
  size_t first = text.size();
  if (KillPointsArmed()) first = text.size() / 2;
  if (!WriteAll(fd, text.data(), first)) throw fail("append failed", errno, true);
  KillPoint("append:torn");
  if (!WriteAll(fd, text.data() + first, text.size() - first))
    throw fail("append failed", errno, true);
  if (::fsync(fd) != 0) throw fail("fsync failed", errno, true);
  if (::close(fd) != 0) throw fail("close failed", errno, false);
  KillPoint("append:synced");
}

std::string SourceDir() {
  if (const char* env = std::getenv("SA_SOURCE_DIR"); env && *env) return env;
  // The binary does not move while it runs: found once.
  static const std::string found = [] {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return std::string(SA_SOURCE_DIR_DEFAULT);
    // An install: <prefix>/bin/skillagent beside <prefix>/share/skillagents.
    const fs::path share = exe.parent_path().parent_path() / "share" / "skillagents";
    if (fs::is_directory(share, ec)) return share.lexically_normal().string();
    // The build tree: the source tree it was configured from.
    const fs::path build = fs::weakly_canonical(SA_BINARY_DIR_DEFAULT, ec);
    if (!ec) {
      const auto [b, e] = std::mismatch(build.begin(), build.end(), exe.begin(), exe.end());
      if (b == build.end()) return std::string(SA_SOURCE_DIR_DEFAULT);
    }
    // Neither: the install's path, so that a missing file is named where it belongs.
    return share.lexically_normal().string();
  }();
  return found;
}

std::string ResolveRelative(const std::string& config_file, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute()) return path;
  fs::path base = fs::path(config_file).parent_path();
  return (base / path).lexically_normal().string();
}

namespace {
std::string WhereMark(const std::string& file, const YAML::Mark& m) {
  if (m.is_null()) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

// Walks the parser's events (before any node is built, so aliases are never expanded) and
// refuses a key given twice in one mapping: yaml-cpp keeps both and lookups find the first, so
// `gamma: 0.9` then `gamma: 0.5` would silently read 0.9. Also counts the documents.
class StructureCheck : public YAML::EventHandler {
 public:
  explicit StructureCheck(const std::string& file) : file_(file) {}

  int documents = 0;
  YAML::Mark second_document = YAML::Mark::null_mark();

  void OnDocumentStart(const YAML::Mark& m) override {
    if (++documents == 2) second_document = m;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { Node(m, nullptr); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { Node(m, nullptr); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    Node(m, &value);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Push(m, false);
  }
  void OnSequenceEnd() override { stack_.pop_back(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Push(m, true);
  }
  void OnMapEnd() override { stack_.pop_back(); }

 private:
  struct Frame {
    bool map = false;
    std::string path;
    bool key_next = true;  // in a mapping: the next node is a key (else its value)
    std::string key;       // the key of the value that follows
    size_t index = 0;      // in a sequence: the next element's index
    std::map<std::string, YAML::Mark> keys;
  };

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  // A node starts: advances the enclosing mapping or sequence and returns the node's key path;
  // a scalar key already seen in the same mapping is refused with both lines.
  std::string Node(const YAML::Mark& m, const std::string* scalar) {
    if (stack_.empty()) return "";
    Frame& f = stack_.back();
    if (!f.map) return f.path + "[" + std::to_string(f.index++) + "]";
    if (!f.key_next) {
      f.key_next = true;
      return Join(f.path, f.key);
    }
    f.key_next = false;
    f.key = scalar ? *scalar : "";
    if (scalar) {
      auto [it, fresh] = f.keys.emplace(*scalar, m);
      if (!fresh) {
        const YAML::Mark& first = it->second;
        auto num = [](int v) { return std::to_string(v + 1); };
        const std::string at =
            first.line == m.line
                ? "on line " + num(m.line) + " (columns " + num(first.column) + " and " +
                      num(m.column) + ")"
                : "at lines " + num(first.line) + " and " + num(m.line);
        throw InputError(WhereMark(file_, m) + ": key '" + Join(f.path, *scalar) +
                         "': given twice, " + at + " (remove one)");
      }
    }
    return "";
  }

  void Push(const YAML::Mark& m, bool map) {
    Frame f;
    f.path = Node(m, nullptr);
    f.map = map;
    stack_.push_back(std::move(f));
  }

  const std::string& file_;
  std::vector<Frame> stack_;
};

YAML::Node ParseOrThrow(const std::string& text, const std::string& name) {
  try {
    StructureCheck check(name);
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      while (parser.HandleNextDocument(check)) {
        if (check.documents > 1)
          throw InputError(WhereMark(name, check.second_document) +
                           ": a second YAML document ('---'); a config file holds one");
      }
    }
    YAML::Node n = check.documents == 0 ? YAML::Node() : YAML::Load(text);
    if (n.IsNull()) throw InputError(name + ": empty config (no keys); expected a mapping of keys");
    if (!n.IsMap())
      throw InputError(Where(name, n) + ": expected a mapping at the top level");
    return n;
  } catch (const YAML::ParserException& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": malformed YAML: " + e.msg);
  }
}
}  // namespace

ConfigReader ConfigReader::FromFile(const std::string& path) {
  return ConfigReader(ParseOrThrow(ReadFile(path, "config file"), path), path, "");
}

ConfigReader ConfigReader::FromString(const std::string& text, const std::string& name) {
  return ConfigReader(ParseOrThrow(text, name), name, "");
}

ConfigReader::ConfigReader(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      used_(std::make_shared<std::set<std::string>>()),
      opened_(std::make_shared<std::set<std::string>>()) {}

std::string ConfigReader::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool ConfigReader::Has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node ConfigReader::Get(const std::string& key) const {
  used_->insert(KeyPath(key));
  if (!node_.IsMap()) return YAML::Node();
  return node_[key];
}

void ConfigReader::Fail(const std::string& key, const std::string& message) const {
  YAML::Node n = node_.IsMap() ? node_[key] : YAML::Node();
  std::string where = (n.IsDefined() && !n.Mark().is_null()) ? Where(file_, n) : Where(file_, node_);
  throw InputError(where + ": key '" + KeyPath(key) + "': " + message);
}

template <typename T>
T ConfigReader::As(const std::string& key, const char* type_name) const {
  YAML::Node n = node_[key];
  if (!n.IsScalar()) Fail(key, std::string("expected ") + type_name);
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    Fail(key, std::string("expected ") + type_name + ", got '" + n.Scalar() + "'");
  }
}

double ConfigReader::Double(const std::string& key, double def, double min, double max) {
  YAML::Node n = Get(key);
  if (!n.IsDefined() || n.IsNull()) return def;
  double v = As<double>(key, "a number");
  if (!std::isfinite(v)) Fail(key, "must be a finite number (got '" + n.Scalar() + "')");
  if (v < min || v > max) {
    std::ostringstream ss;
    ss << "out of range [" << min << ", " << max << "] (got " << v << ")";
    Fail(key, ss.str());
  }
  return v;
}

double ConfigReader::PositiveDouble(const std::string& key, double def) {
  double v = Double(key, def);
  if (!(v > 0)) {
    std::ostringstream ss;
    ss << "must be > 0 (got " << v << ")";
    Fail(key, ss.str());
  }
  return v;
}

int64_t ConfigReader::Int(const std::string& key, int64_t def, int64_t min, int64_t max) {
  YAML::Node n = Get(key);
  if (!n.IsDefined() || n.IsNull()) return def;
  auto out_of_range = [&](const std::string& got) {
    Fail(key, "out of range [" + std::to_string(min) + ", " + std::to_string(max) + "] (got " +
                  got + ")");
  };
  if (n.IsScalar()) {
    // Digits that do not fit in 64 bits are out of range, not "not an integer".
    const std::string& s = n.Scalar();
    const size_t start = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
    if (s.size() > start + 18 &&
        s.find_first_not_of("0123456789", start) == std::string::npos) {
      errno = 0;
      (void)std::strtoll(s.c_str(), nullptr, 10);
      if (errno == ERANGE) out_of_range(s);
    }
  }
  int64_t v = As<int64_t>(key, "an integer");
  if (v < min || v > max) out_of_range(std::to_string(v));
  return v;
}

int ConfigReader::Int32(const std::string& key, int def, int min, int max) {
  return static_cast<int>(Int(key, def, min, max));
}

bool ConfigReader::Bool(const std::string& key, bool def) {
  YAML::Node n = Get(key);
  if (!n.IsDefined() || n.IsNull()) return def;
  return As<bool>(key, "true or false");
}

std::string ConfigReader::String(const std::string& key, const std::string& def) {
  YAML::Node n = Get(key);
  if (!n.IsDefined() || n.IsNull()) return def;
  return As<std::string>(key, "a string");
}

std::string ConfigReader::RequiredString(const std::string& key) {
  if (!Has(key)) Fail(key, "required");
  return String(key, "");
}

std::string ConfigReader::Choice(const std::string& key, const std::string& def,
                                 const std::vector<std::string>& choices) {
  std::string v = String(key, def);
  for (const auto& c : choices)
    if (c == v) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  Fail(key, "must be one of {" + list + "} (got '" + v + "')");
}

std::vector<double> ConfigReader::Doubles(const std::string& key, const std::vector<double>& def,
                                          size_t n) {
  YAML::Node node = Get(key);
  if (!node.IsDefined() || node.IsNull()) return def;
  if (!node.IsSequence()) Fail(key, "expected a list of numbers");
  if (n > 0 && node.size() != n)
    Fail(key, "expected " + std::to_string(n) + " numbers, got " + std::to_string(node.size()));
  std::vector<double> out;
  for (const auto& e : node) {
    try {
      const double v = e.as<double>();
      if (!std::isfinite(v))
        throw InputError(Where(file_, e) + ": key '" + KeyPath(key) +
                         "': must be a finite number (got '" + e.Scalar() + "')");
      out.push_back(v);
    } catch (const YAML::Exception&) {
      throw InputError(Where(file_, e) + ": key '" + KeyPath(key) + "': expected a number" +
                       (e.IsScalar() ? ", got '" + e.Scalar() + "'" : ""));
    }
  }
  return out;
}

std::pair<double, double> ConfigReader::Range(const std::string& key,
                                              std::pair<double, double> def, double min,
                                              double max) {
  std::vector<double> v = Doubles(key, {def.first, def.second}, 2);
  if (v[0] > v[1]) Fail(key, "range must be [lo, hi] with lo <= hi");
  if (v[0] < min || v[1] > max) {
    std::ostringstream ss;
    ss << "range must lie within [" << min << ", " << max << "]";
    Fail(key, ss.str());
  }
  return {v[0], v[1]};
}

ConfigReader ConfigReader::Child(const std::string& key) {
  YAML::Node n = Get(key);
  if (n.IsDefined() && !n.IsNull() && !n.IsMap()) Fail(key, "expected a mapping");
  ConfigReader c((n.IsDefined() && !n.IsNull()) ? n : YAML::Node(YAML::NodeType::Map), file_,
                 KeyPath(key));
  c.used_ = used_;
  c.opened_ = opened_;
  opened_->insert(KeyPath(key));
  return c;
}

size_t ConfigReader::SequenceSize(const std::string& key) {
  YAML::Node n = Get(key);
  if (!n.IsDefined() || n.IsNull()) return 0;
  if (!n.IsSequence()) Fail(key, "expected a list");
  return n.size();
}

ConfigReader ConfigReader::ChildAt(const std::string& key, size_t i) {
  YAML::Node seq = Get(key);
  YAML::Node n = seq[i];
  std::string p = KeyPath(key) + "[" + std::to_string(i) + "]";
  if (!n.IsMap()) throw InputError(Where(file_, n) + ": key '" + p + "': expected a mapping");
  ConfigReader c(n, file_, p);
  c.used_ = used_;
  c.opened_ = opened_;
  opened_->insert(p);
  return c;
}

void ConfigReader::CheckUsed(const YAML::Node& node, const std::string& path) const {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = KeyName(file_, kv.first, path);
      std::string p = path.empty() ? key : path + "." + key;
      if (!used_->count(p))
        throw InputError(Where(file_, kv.first) + ": unknown key '" + p + "'");
      if (opened_->count(p) || kv.second.IsSequence()) CheckUsed(kv.second, p);
    }
  } else if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      std::string p = path + "[" + std::to_string(i) + "]";
      if (opened_->count(p)) CheckUsed(node[i], p);
    }
  }
}

void ConfigReader::Finish() const { CheckUsed(node_, path_); }

}  // namespace sa

// Strict YAML configuration reading (docs/architecture.md habit 3): plain structs with defaults, every
// unknown key, wrong type or out-of-range value is an error naming file:line:column and the key path.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace sa {

/// Bad user input (config, file, usage). The CLI maps it to exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A job that ran but failed (e.g. training diverged). The CLI maps it to exit code 1.
class JobFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "file:line:col" of a node (1-based), or just "file" when the node has no position.
std::string Where(const std::string& file, const YAML::Node& node);

/// The name of a mapping key; throws InputError (naming file, line and the mapping's `path`) for a
/// list or mapping used as a key ("? [a, b]: 1", "{a: 1}: 2"), which has no name.
std::string KeyName(const std::string& file, const YAML::Node& key, const std::string& path);

/// Reads one YAML mapping strictly. Every accessor records the key it read; Finish() rejects any
/// key that no accessor asked for. Child() returns a reader for a nested mapping.
class ConfigReader {
 public:
  /// Parses a file; throws InputError for a missing file, a directory or other non-regular file,
  /// malformed YAML (with its position), an empty file, a key given twice in one mapping (naming
  /// both lines) or a second YAML document.
  static ConfigReader FromFile(const std::string& path);
  /// Parses YAML text (checked as FromFile); `name` stands in for the file name in messages.
  static ConfigReader FromString(const std::string& text, const std::string& name);

  ConfigReader(YAML::Node node, std::string file, std::string path);

  bool Has(const std::string& key) const;

  double Double(const std::string& key, double def,
                double min = -std::numeric_limits<double>::infinity(),
                double max = std::numeric_limits<double>::infinity());
  /// Requires min < value (exclusive lower bound), e.g. stiffness > 0.
  double PositiveDouble(const std::string& key, double def);
  int64_t Int(const std::string& key, int64_t def, int64_t min = std::numeric_limits<int64_t>::min(),
              int64_t max = std::numeric_limits<int64_t>::max());
  /// An integer stored as int: as Int, with the bounds clipped to int's range (never a silent
  /// narrowing of e.g. 3000000000).
  int Int32(const std::string& key, int def, int min = std::numeric_limits<int>::min(),
            int max = std::numeric_limits<int>::max());
  bool Bool(const std::string& key, bool def);
  std::string String(const std::string& key, const std::string& def);
  std::string RequiredString(const std::string& key);
  /// A string that must be one of `choices`.
  std::string Choice(const std::string& key, const std::string& def,
                     const std::vector<std::string>& choices);
  /// A sequence of numbers of fixed length (n > 0) or any length (n == 0).
  std::vector<double> Doubles(const std::string& key, const std::vector<double>& def, size_t n = 0);
  /// A [lo, hi] range with min <= lo <= hi <= max.
  std::pair<double, double> Range(const std::string& key, std::pair<double, double> def,
                                  double min = -std::numeric_limits<double>::infinity(),
                                  double max = std::numeric_limits<double>::infinity());

  /// Nested mapping; an absent key yields an empty reader (all defaults).
  ConfigReader Child(const std::string& key);
  /// Number of elements of a sequence (0 if absent); error if present and not a sequence.
  size_t SequenceSize(const std::string& key);
  /// Element i of a sequence of mappings.
  ConfigReader ChildAt(const std::string& key, size_t i);

  /// Throws InputError naming the first key anywhere below this reader that no accessor read.
  void Finish() const;

  /// Throws InputError at `key`'s position (or the mapping's) with `message`.
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node Get(const std::string& key) const;
  std::string KeyPath(const std::string& key) const;
  template <typename T>
  T As(const std::string& key, const char* type_name) const;

  void CheckUsed(const YAML::Node& node, const std::string& path) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  // Key paths read so far and mappings opened as children, shared by a root and its children.
  std::shared_ptr<std::set<std::string>> used_;
  std::shared_ptr<std::set<std::string>> opened_;
};

/// The data folder the CLI's defaults live in (configs/, models/, scripts/): the SA_SOURCE_DIR
/// environment variable if set; else <exe dir>/../share/skillagents when that exists (an
/// installed binary, `cmake --install`); else the source tree a binary in the build tree was
/// configured from; else the install's path (a binary copied elsewhere names what it misses).
std::string SourceDir();

/// Resolves `path` relative to the directory of `config_file` if relative; keeps absolute paths.
std::string ResolveRelative(const std::string& config_file, const std::string& path);

/// Largest config file ReadFile reads by default (configs are a few kB).
constexpr size_t kMaxConfigBytes = size_t{16} << 20;

/// Reads a whole regular file of at most `max_bytes`; InputError (naming the path) if it cannot be
/// opened, is a directory, FIFO, device or socket (never blocks on a FIFO, never reads /dev/zero
/// without end) or is larger. `what` names the file's role in messages ("config file", ...).
std::string ReadFile(const std::string& path, const std::string& what = "file",
                     size_t max_bytes = kMaxConfigBytes);

/// Writes a file atomically and durably: the content goes to a temporary file of a unique name
/// in the same folder (mkstemp: `.<name>.tmp-XXXXXX`, so two writers never share one), which is
/// fsynced, closed (with its error checked), renamed over `path`, and the folder is fsynced, so
/// after a crash or power loss `path` holds the old or the new content, never a part. A symlink
/// at `path` is kept and its target written. Any failure (read-only folder, full disk, ...) throws
/// JobFailed naming the path and the system's reason, removes the temporary file and leaves the
/// old file as it was.
void WriteFileAtomic(const std::string& path, const std::string& content);

/// The file WriteFileAtomic(path, ...) writes: `path`, or the final target if it is a symlink.
std::string WriteTarget(const std::string& path);

/// Appends `text` to an existing file (O_APPEND) and fsyncs it; JobFailed naming the path on any
/// error (a short write, ENOSPC, EIO at close).
void AppendToFile(const std::string& path, const std::string& text);

/// True for a name WriteFileAtomic gives its temporary files (`.<name>.tmp-XXXXXX`).
bool IsAtomicWriteTemporary(const std::string& filename);

/// Removes the temporary files a killed WriteFileAtomic left in `dir` (not recursive). Only
/// for a folder no other process writes (e.g. a run folder whose lock is held). Returns how many.
int RemoveAtomicWriteTemporaries(const std::string& dir);

}  // namespace sa

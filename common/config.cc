#include "common/config.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sa {

std::string Where(const std::string& file, const YAML::Node& node) {
  if (!node.IsDefined() || node.Mark().is_null()) return file;
  return file + ":" + std::to_string(node.Mark().line + 1) + ":" +
         std::to_string(node.Mark().column + 1);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file (" + std::strerror(errno) + ")");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteFileAtomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw InputError(path + ": cannot write (" + std::strerror(errno) + ")");
  size_t done = 0;
  while (done < content.size()) {
    ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      ::close(fd);
      throw InputError(path + ": write failed (" + std::strerror(errno) + ")");
    }
    done += static_cast<size_t>(n);
  }
  ::fsync(fd);
  ::close(fd);
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw InputError(path + ": rename failed (" + std::strerror(errno) + ")");
}

std::string SourceDir() {
  if (const char* env = std::getenv("SA_SOURCE_DIR"); env && *env) return env;
#ifdef SA_SOURCE_DIR_DEFAULT
  return SA_SOURCE_DIR_DEFAULT;
#else
  return ".";
#endif
}

std::string ResolveRelative(const std::string& config_file, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute()) return path;
  fs::path base = fs::path(config_file).parent_path();
  return (base / path).lexically_normal().string();
}

namespace {
YAML::Node ParseOrThrow(const std::string& text, const std::string& name) {
  try {
    YAML::Node n = YAML::Load(text);
    if (n.IsNull()) n = YAML::Node(YAML::NodeType::Map);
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
  if (!std::filesystem::exists(path)) throw InputError(path + ": file not found");
  return ConfigReader(ParseOrThrow(ReadFile(path), path), path, "");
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
  if (!std::isfinite(v)) Fail(key, "must be finite");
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
  int64_t v = As<int64_t>(key, "an integer");
  if (v < min || v > max) {
    std::ostringstream ss;
    ss << "out of range [" << min << ", " << max << "] (got " << v << ")";
    Fail(key, ss.str());
  }
  return v;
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
      double v = e.as<double>();
      if (!std::isfinite(v)) Fail(key, "must be finite");
      out.push_back(v);
    } catch (const YAML::Exception&) {
      throw InputError(Where(file_, e) + ": key '" + KeyPath(key) + "': expected a number");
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
      std::string key = kv.first.as<std::string>();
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

#include "ppo/checkpoint.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "common/config.h"

namespace sa::ppo {

namespace {
constexpr char kMagic[8] = {'S', 'A', 'P', 'P', 'O', 'C', 'K', 'P'};
constexpr size_t kHeader = kCheckpointHeaderBytes;

template <typename T>
void Append(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

struct Cursor {
  const std::string& s;
  size_t pos;
  const std::string& file;
  template <typename T>
  T Take() {
    if (pos + sizeof(T) > s.size()) throw InputError(file + ": checkpoint is truncated");
    T v;
    std::memcpy(&v, s.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  void Need(uint64_t bytes) {
    if (bytes > s.size() - pos) throw InputError(file + ": checkpoint is truncated");
  }
};
}  // namespace

uint64_t Fnv1a64(const char* data, size_t n) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string CheckpointHeader(std::string_view payload, uint32_t record_count, uint32_t version) {
  std::string out(kMagic, 8);
  Append<uint32_t>(out, version);
  Append<uint32_t>(out, record_count);
  Append<uint64_t>(out, payload.size());
  Append<uint64_t>(out, Fnv1a64(payload.data(), payload.size()));
  return out;
}

void ObsNormalization::Apply(const double* obs, double* out) const {
  const int n = static_cast<int>(mean.size());
  if (!enabled) {
    std::copy(obs, obs + n, out);
    return;
  }
  for (int i = 0; i < n; ++i)
    out[i] = std::clamp((obs[i] - mean[i]) / std::sqrt(var[i] + epsilon), -clip, clip);
}

policies::PolicyData ToPolicyData(const CheckpointPolicy& c, const std::string& source) {
  policies::PolicyData d;
  d.skill = c.skill;
  d.obs_names = c.obs_names;
  d.act_names = c.act_names;
  d.actor = c.actor;
  d.obs_norm.enabled = c.obs_norm.enabled;
  d.obs_norm.mean.assign(c.obs_norm.mean.data(), c.obs_norm.mean.data() + c.obs_norm.mean.size());
  d.obs_norm.var.assign(c.obs_norm.var.data(), c.obs_norm.var.data() + c.obs_norm.var.size());
  d.obs_norm.clip = c.obs_norm.clip;
  d.obs_norm.eps = c.obs_norm.epsilon;
  d.log_std.assign(c.log_std.data(), c.log_std.data() + c.log_std.size());
  d.train_config_yaml = c.train_config_yaml;
  d.env_config_yaml = c.env_config_yaml;
  d.train_steps = c.steps;
  d.seed = c.seed;
  d.producer = c.version.empty() ? "skillagent" : c.version;
  d.source = source;
  // The defaults (scale 1, offset 0, bounds [-1, 1]) clip the mean to [-1, 1] as the trainer does.
  policies::FillDefaults(d);
  policies::ValidatePolicyData(d, source);
  return d;
}

void CheckpointData::Put(const std::string& name, std::vector<double> v) {
  CheckpointRecord r;
  r.type = 1;
  r.f64 = std::move(v);
  records_[name] = std::move(r);
}
void CheckpointData::Put(const std::string& name, std::vector<uint64_t> v) {
  CheckpointRecord r;
  r.type = 2;
  r.u64 = std::move(v);
  records_[name] = std::move(r);
}
void CheckpointData::PutString(const std::string& name, std::string s) {
  CheckpointRecord r;
  r.type = 3;
  r.bytes = std::move(s);
  records_[name] = std::move(r);
}

const CheckpointRecord& CheckpointData::Get(const std::string& name, uint8_t type) const {
  auto it = records_.find(name);
  if (it == records_.end()) throw InputError(file_ + ": checkpoint has no record '" + name + "'");
  if (it->second.type != type)
    throw InputError(file_ + ": checkpoint record '" + name + "' has the wrong type");
  return it->second;
}

const std::vector<double>& CheckpointData::F64(const std::string& name, int64_t n) const {
  const auto& v = Get(name, 1).f64;
  if (n >= 0 && static_cast<int64_t>(v.size()) != n)
    throw InputError(file_ + ": checkpoint record '" + name + "' has " + std::to_string(v.size()) +
                     " values, expected " + std::to_string(n));
  return v;
}
const std::vector<uint64_t>& CheckpointData::U64(const std::string& name, int64_t n) const {
  const auto& v = Get(name, 2).u64;
  if (n >= 0 && static_cast<int64_t>(v.size()) != n)
    throw InputError(file_ + ": checkpoint record '" + name + "' has " + std::to_string(v.size()) +
                     " values, expected " + std::to_string(n));
  return v;
}
const std::string& CheckpointData::String(const std::string& name) const {
  return Get(name, 3).bytes;
}

std::string CheckpointData::Serialize() const {
  std::string payload;
  for (const auto& [name, r] : records_) {
    Append<uint32_t>(payload, static_cast<uint32_t>(name.size()));
    payload += name;
    Append<uint8_t>(payload, r.type);
    if (r.type == 1) {
      Append<uint64_t>(payload, r.f64.size());
      payload.append(reinterpret_cast<const char*>(r.f64.data()), r.f64.size() * sizeof(double));
    } else if (r.type == 2) {
      Append<uint64_t>(payload, r.u64.size());
      payload.append(reinterpret_cast<const char*>(r.u64.data()), r.u64.size() * sizeof(uint64_t));
    } else {
      Append<uint64_t>(payload, r.bytes.size());
      payload += r.bytes;
    }
  }
  return CheckpointHeader(payload, static_cast<uint32_t>(records_.size())) + payload;
}

CheckpointData CheckpointData::Parse(const std::string& s, const std::string& file) {
  CheckpointData d;
  d.file_ = file;
  if (s.size() < kHeader || std::memcmp(s.data(), kMagic, 8) != 0)
    throw InputError(file + ": not a skillagent checkpoint (bad magic)");
  Cursor c{s, 8, file};
  const uint32_t version = c.Take<uint32_t>();
  if (version > kCheckpointVersion)
    throw InputError(file + ": checkpoint format version " + std::to_string(version) +
                     " is newer than this build supports (" +
                     std::to_string(kCheckpointVersion) + ")");
  const uint32_t count = c.Take<uint32_t>();
  const uint64_t size = c.Take<uint64_t>();
  const uint64_t sum = c.Take<uint64_t>();
  if (size != s.size() - kHeader)
    throw InputError(file + ": checkpoint is truncated or has trailing data (payload " +
                     std::to_string(s.size() - kHeader) + " bytes, header says " +
                     std::to_string(size) + ")");
  if (Fnv1a64(s.data() + kHeader, size) != sum)
    throw InputError(file + ": checkpoint checksum mismatch (corrupt file)");
  for (uint32_t i = 0; i < count; ++i) {
    const uint32_t len = c.Take<uint32_t>();
    c.Need(len);
    std::string name = s.substr(c.pos, len);
    c.pos += len;
    CheckpointRecord r;
    r.type = c.Take<uint8_t>();
    const uint64_t n = c.Take<uint64_t>();
    if (r.type == 1 || r.type == 2) {
      if (n > (s.size() - c.pos) / 8) throw InputError(file + ": checkpoint is truncated");
      // An empty record has no data() to copy into (memcpy's pointers must not be null).
      if (r.type == 1) {
        r.f64.resize(n);
        if (n > 0) std::memcpy(r.f64.data(), s.data() + c.pos, n * 8);
      } else {
        r.u64.resize(n);
        if (n > 0) std::memcpy(r.u64.data(), s.data() + c.pos, n * 8);
      }
      c.pos += n * 8;
    } else if (r.type == 3) {
      c.Need(n);
      r.bytes = s.substr(c.pos, n);
      c.pos += n;
    } else {
      throw InputError(file + ": checkpoint record '" + name + "' has unknown type " +
                       std::to_string(r.type));
    }
    d.records_[name] = std::move(r);
  }
  if (c.pos != s.size()) throw InputError(file + ": checkpoint has trailing data");
  return d;
}

CheckpointData CheckpointData::Read(const std::string& path) {
  return Parse(ReadFile(path, "checkpoint", kMaxCheckpointBytes), path);
}

void CheckpointData::Write(const std::string& path) const { WriteFileAtomic(path, Serialize()); }

std::string ResolveCheckpointPath(const std::string& run_or_file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(run_or_file, ec)) {
    for (const char* name : {"checkpoints/best.ckpt", "checkpoints/last.ckpt"}) {
      const fs::path p = fs::path(run_or_file) / name;
      if (fs::exists(p, ec)) return p.string();
      if (ec) throw InputError(p.string() + ": cannot open checkpoint (" + ec.message() + ")");
    }
    throw InputError(run_or_file + ": run folder has no checkpoints/best.ckpt or last.ckpt");
  }
  if (fs::symlink_status(run_or_file, ec).type() == fs::file_type::not_found)
    throw InputError(run_or_file + ": no such checkpoint or run");
  return run_or_file;  // a dangling or looping link, no permission, ...: ReadFile names them
}

namespace {
std::vector<std::string> SplitLines(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start < s.size()) {
    size_t e = s.find('\n', start);
    if (e == std::string::npos) e = s.size();
    out.push_back(s.substr(start, e - start));
    start = e + 1;
  }
  return out;
}
}  // namespace

CheckpointPolicy LoadCheckpointPolicy(const std::string& run_or_file) {
  const std::string path = ResolveCheckpointPath(run_or_file);
  CheckpointData d = CheckpointData::Read(path);
  CheckpointPolicy p;
  // Dimensions from the file, positive and bounded before any size arithmetic (a wrapped
  // negative int made the layer size overflow to 0 and pass the length check).
  auto dim = [&path](const char* record, uint64_t v) {
    constexpr uint64_t kMaxDim = uint64_t{1} << 16;
    if (v < 1 || v > kMaxDim)
      throw InputError(path + ": checkpoint record '" + record + "' is " + std::to_string(v) +
                       ", not a dimension in [1, " + std::to_string(kMaxDim) + "]");
    return static_cast<int>(v);
  };
  p.skill = d.String("meta/skill");
  p.obs_dim = dim("meta/obs_dim", d.GetU64("meta/obs_dim"));
  p.act_dim = dim("meta/act_dim", d.GetU64("meta/act_dim"));
  p.obs_names = SplitLines(d.String("meta/obs_names"));
  p.act_names = SplitLines(d.String("meta/act_names"));
  p.train_config_yaml = d.String("meta/train_config");
  p.env_config_yaml = d.String("meta/env_config");
  p.seed = d.GetU64("meta/seed");
  p.steps = static_cast<int64_t>(d.GetU64("state/steps"));
  p.version = d.String("meta/version");
  p.kind = d.String("meta/kind");
  const auto& hidden = d.U64("meta/hidden");
  const auto& params = d.F64("model/params");
  // Actor layers lie first in the flat vector: W (out x in, column-major), b, per layer.
  size_t off = 0;
  int in = p.obs_dim;
  std::vector<int> outs;
  for (uint64_t h : hidden) outs.push_back(dim("meta/hidden", h));
  outs.push_back(p.act_dim);
  p.actor.activation = policies::Activation::kTanh;
  for (int out : outs) {
    const size_t need = static_cast<size_t>(in) * out + out;
    if (off + need > params.size())
      throw InputError(path + ": checkpoint record 'model/params' is too short for the network");
    policies::DenseLayer l;
    l.w = Eigen::Map<const Eigen::MatrixXd>(params.data() + off, out, in);
    l.b = Eigen::Map<const Eigen::VectorXd>(params.data() + off + size_t(in) * out, out);
    p.actor.layers.push_back(std::move(l));
    off += need;
    in = out;
  }
  if (off + p.act_dim > params.size())
    throw InputError(path + ": checkpoint record 'model/params' is too short for log_std");
  p.log_std = Eigen::Map<const Eigen::VectorXd>(params.data() + off, p.act_dim);
  p.obs_norm.enabled = d.GetU64("norm/obs_enabled") != 0;
  const auto& mean = d.F64("norm/obs_mean", p.obs_dim);
  const auto& var = d.F64("norm/obs_var", p.obs_dim);
  p.obs_norm.mean = Eigen::Map<const Eigen::VectorXd>(mean.data(), p.obs_dim);
  p.obs_norm.var = Eigen::Map<const Eigen::VectorXd>(var.data(), p.obs_dim);
  p.obs_norm.clip = d.GetF64("norm/clip_obs");
  p.obs_norm.epsilon = d.GetF64("norm/epsilon");
  for (const auto& l : p.actor.layers)
    if (!l.w.allFinite() || !l.b.allFinite())
      throw InputError(path + ": checkpoint actor weights are not finite");
  if (!p.log_std.allFinite() || !p.obs_norm.mean.allFinite() || !p.obs_norm.var.allFinite())
    throw InputError(path + ": checkpoint log_std or normalisation is not finite");
  return p;
}

}  // namespace sa::ppo

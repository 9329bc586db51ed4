#include "export/policy_writer.h"

#include <hdf5.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/config.h"
#include "common/rng.h"
#include "policies/checksum.h"
#include "policies/hdf5_util.h"
#include "policies/policy_format.h"

namespace sa::exporter {
namespace {

using policies::PolicyData;
using policies::h5::Handle;
namespace format = policies::format;

[[noreturn]] void Hdf5Fail(const std::string& what) {
  throw JobFailed("writing the policy file: " + what + " (" + policies::h5::LastError() + ")");
}

class Writer {
 public:
  explicit Writer(hid_t file) : file_(file) {
    gcpl_ = Handle(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
    dcpl_ = Handle(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    // No modification/creation times in object headers: byte-identical exports.
    if (!gcpl_.ok() || !dcpl_.ok() || H5Pset_obj_track_times(gcpl_.get(), 0) < 0 ||
        H5Pset_obj_track_times(dcpl_.get(), 0) < 0)
      Hdf5Fail("property lists");
  }

  void Group(const std::string& name) {
    Handle g(H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, gcpl_.get(), H5P_DEFAULT), H5Gclose);
    if (!g.ok()) Hdf5Fail("group " + name);
  }

  void Doubles(const std::string& name, const std::vector<hsize_t>& dims, const double* v) {
    Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
    Handle d(H5Dcreate2(file_, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                        dcpl_.get(), H5P_DEFAULT),
             H5Dclose);
    if (!d.ok() || H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0)
      Hdf5Fail("dataset " + name);
  }

  /// A scalar string dataset (scalar = true) or a 1-D array of fixed-length strings.
  void Strings(const std::string& name, const std::vector<std::string>& v, bool scalar) {
    size_t len = 1;
    for (const auto& s : v) len = std::max(len, s.size() + 1);
    Handle type = StringType(len);
    const hsize_t n = v.size();
    Handle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
    std::vector<char> buf(len * std::max<size_t>(1, v.size()), 0);
    for (size_t i = 0; i < v.size(); ++i) std::copy(v[i].begin(), v[i].end(), buf.begin() + i * len);
    Handle d(H5Dcreate2(file_, name.c_str(), type.get(), space.get(), H5P_DEFAULT, dcpl_.get(),
                        H5P_DEFAULT),
             H5Dclose);
    if (!d.ok() || H5Dwrite(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
      Hdf5Fail("dataset " + name);
  }

  void AttrString(const std::string& obj, const std::string& name, const std::string& value) {
    Handle type = StringType(value.size() + 1);
    Attr(obj, name, type.get(), type.get(), value.c_str());
  }
  void AttrInt(const std::string& obj, const std::string& name, int64_t v) {
    Attr(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &v);
  }
  void AttrUint(const std::string& obj, const std::string& name, uint64_t v) {
    Attr(obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &v);
  }
  void AttrDouble(const std::string& obj, const std::string& name, double v) {
    Attr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v);
  }

 private:
  static Handle StringType(size_t len) {
    Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
    if (!t.ok() || H5Tset_size(t.get(), len) < 0 || H5Tset_strpad(t.get(), H5T_STR_NULLTERM) < 0 ||
        H5Tset_cset(t.get(), H5T_CSET_UTF8) < 0)
      Hdf5Fail("string type");
    return t;
  }
  void Attr(const std::string& obj, const std::string& name, hid_t file_type, hid_t mem_type,
            const void* v) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate_by_name(file_, obj.c_str(), name.c_str(), file_type, space.get(),
                               H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose);
    if (!a.ok() || H5Awrite(a.get(), mem_type, v) < 0)
      Hdf5Fail("attribute " + name + " of " + obj);
  }

  hid_t file_;
  Handle gcpl_, dcpl_;
};

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Writes the HDF5 part to a temporary file and returns its bytes (user block still zero).
std::string Hdf5Bytes(const PolicyData& d) {
  namespace fs = std::filesystem;
  static std::atomic<int> counter{0};
  const fs::path tmp = fs::temp_directory_path() /
                       ("skillagents-export-" + std::to_string(::getpid()) + "-" +
                        std::to_string(counter++) + ".h5");
  struct Remove {
    fs::path p;
    ~Remove() {
      std::error_code ec;
      fs::remove(p, ec);
    }
  } remove{tmp};
  {
    auto lock = policies::h5::Lock();
    Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    // Superblock v2 and v2 object headers: HDF5 checksums all metadata (H5F_LIBVER_V18).
    if (!fcpl.ok() || !fapl.ok() || H5Pset_userblock(fcpl.get(), format::kUserBlockSize) < 0 ||
        H5Pset_obj_track_times(fcpl.get(), 0) < 0 ||
        H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_LATEST) < 0)
      Hdf5Fail("file property lists");
    Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose);
    if (!file.ok()) Hdf5Fail("cannot create " + tmp.string());
    Writer w(file.get());
    const hsize_t o = d.obs_dim(), a = d.act_dim();
    w.AttrString("/", "format", format::kFormatName);
    w.AttrInt("/", "format_version", format::kFormatVersion);
    w.AttrString("/", "skill", d.skill);
    w.AttrString("/", "producer", d.producer);
    w.AttrString("/", "source", d.source);
    w.AttrString("/", "activation", policies::ActivationName(d.actor.activation));
    w.AttrInt("/", "obs_dim", d.obs_dim());
    w.AttrInt("/", "act_dim", d.act_dim());
    w.AttrInt("/", "num_layers", static_cast<int64_t>(d.actor.layers.size()));
    w.AttrInt("/", "weights_crc32", policies::WeightsChecksum(d));
    w.Group("/actor");
    for (size_t i = 0; i < d.actor.layers.size(); ++i) {
      const auto& l = d.actor.layers[i];
      const std::string g = "/actor/layer_" + std::to_string(i);
      w.Group(g);
      // Eigen's column-major out x in is row-major [in][out]: y = x @ kernel + bias.
      w.Doubles(g + "/kernel", {hsize_t(l.w.cols()), hsize_t(l.w.rows())}, l.w.data());
      w.Doubles(g + "/bias", {hsize_t(l.b.size())}, l.b.data());
    }
    w.Group("/obs");
    w.AttrInt("/obs", "normalize", d.obs_norm.enabled ? 1 : 0);
    w.AttrDouble("/obs", "clip", d.obs_norm.clip);
    w.AttrDouble("/obs", "epsilon", d.obs_norm.eps);
    w.Strings("/obs/names", d.obs_names, false);
    w.Doubles("/obs/mean", {o}, d.obs_norm.mean.data());
    w.Doubles("/obs/var", {o}, d.obs_norm.var.data());
    w.Group("/action");
    w.Strings("/action/names", d.act_names, false);
    w.Doubles("/action/scale", {a}, d.action_scale.data());
    w.Doubles("/action/offset", {a}, d.action_offset.data());
    w.Doubles("/action/low", {a}, d.action_low.data());
    w.Doubles("/action/high", {a}, d.action_high.data());
    w.Doubles("/action/log_std", {a}, d.log_std.data());
    w.Group("/train");
    w.AttrInt("/train", "steps", d.train_steps);
    w.AttrUint("/train", "seed", d.seed);
    w.AttrString("/train", "command", d.command);
    w.Strings("/train/config_yaml", {d.train_config_yaml}, true);
    w.Strings("/train/env_config_yaml", {d.env_config_yaml}, true);
    w.Group("/reference");
    const hsize_t n = d.reference_count;
    w.Doubles("/reference/obs", {n, o}, d.reference_obs.data());
    w.Doubles("/reference/actor_output", {n, a}, d.reference_actor_output.data());
    w.Doubles("/reference/action", {n, a}, d.reference_action.data());
    if (H5Fclose(file.get()) < 0) Hdf5Fail("closing the file");
    file = Handle();
  }
  return ReadBytes(tmp.string());
}

void Seal(std::string& image, const std::string& where) {
  if (image.size() < format::kUserBlockSize + 8 ||
      image.compare(format::kUserBlockSize, 8, "\x89HDF\r\n\x1a\n", 8) != 0)
    throw InputError(where + ": no HDF5 superblock after a " +
                     std::to_string(format::kUserBlockSize) + "-byte user block");
  const uint32_t crc = policies::Crc32(image.data() + format::kUserBlockSize,
                                       image.size() - format::kUserBlockSize);
  image.replace(0, format::kUserBlockSize,
                format::MakeHeader(format::kFormatVersion, image.size(), crc));
}

}  // namespace

void AddReferenceSet(PolicyData& d, const ExportOptions& options) {
  policies::FillDefaults(d);
  const int o = d.obs_dim(), a = d.act_dim();
  if (d.reference_count == 0) {
    const int n = std::max(1, options.reference_count);
    d.reference_count = n;
    d.reference_obs.assign(size_t(n) * o, 0.0);
    uint64_t s = options.reference_seed;
    for (int r = 0; r < n; ++r) {
      for (int i = 0; i < o; ++i) {
        const double sd = std::sqrt(std::max(0.0, d.obs_norm.var[i]) + d.obs_norm.eps);
        const double u = r == 0 ? 0.0 : ((SplitMixNext(s) >> 11) * 0x1.0p-53) * 4.0 - 2.0;
        d.reference_obs[size_t(r) * o + i] = d.obs_norm.mean[i] + sd * u;
      }
    }
    d.reference_actor_output.clear();
    d.reference_action.clear();
  }
  if (d.reference_actor_output.empty() && d.reference_action.empty()) {
    PolicyData copy = d;
    copy.reference_count = 0;
    copy.reference_obs.clear();
    auto policy = policies::Policy::FromData(std::move(copy), "export");
    policies::PolicyWorkspace ws(*policy);
    d.reference_actor_output.assign(size_t(d.reference_count) * a, 0.0);
    d.reference_action.assign(size_t(d.reference_count) * a, 0.0);
    for (int r = 0; r < d.reference_count; ++r) {
      const double* obs = d.reference_obs.data() + size_t(r) * o;
      policy->ActorOutput(obs, ws, d.reference_actor_output.data() + size_t(r) * a);
      policy->Act(obs, ws, d.reference_action.data() + size_t(r) * a);
    }
  }
}

std::string PolicyFileImage(PolicyData data, const ExportOptions& options) {
  policies::FillDefaults(data);
  policies::ValidatePolicyData(data, "export");
  AddReferenceSet(data, options);
  // Verifies the reference set (a trainer-provided one must be reproduced by the runtime).
  policies::Policy::FromData(data, "export");
  std::string image = Hdf5Bytes(data);
  Seal(image, "export");
  return image;
}

void WritePolicyFile(const PolicyData& data, const std::string& path,
                     const ExportOptions& options) {
  const std::string image = PolicyFileImage(data, options);
  std::error_code ec;
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  WriteFileAtomic(path, image);
  policies::Policy::Load(path);  // read back: what we wrote must load
}

void ResealPolicyFile(const std::string& path) {
  std::string image = ReadBytes(path);
  Seal(image, path);
  WriteFileAtomic(path, image);
}

}  // namespace sa::exporter

#include "tests/export/test_util.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/config.h"
#include "export/policy_writer.h"

namespace sa::testing {

std::string ImageOf(const policies::PolicyData& data) { return exporter::PolicyFileImage(data); }

std::string ValidImage() {
  static const std::string image =
      ImageOf(policies::RandomPolicyData(10, {64, 64}, 3, 2024));
  return image;
}

std::string TempPath(const std::string& stem) {
  static std::atomic<int> n{0};
  return (std::filesystem::temp_directory_path() /
          ("sa-test-" + std::to_string(::getpid()) + "-" + std::to_string(n++) + "-" + stem))
      .string();
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteAll(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

std::string EditImage(const std::string& image, const std::function<void(hid_t)>& edit) {
  const std::string path = TempPath("edit.h5");
  WriteAll(path, image);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  EXPECT_GE(f, 0);
  edit(f);
  EXPECT_GE(H5Fclose(f), 0);
  exporter::ResealPolicyFile(path);
  std::string out = ReadAll(path);
  std::filesystem::remove(path);
  return out;
}

std::string LoadError(const std::string& image, const std::string& name) {
  try {
    auto p = policies::Policy::LoadImage(image, name);
    // A policy that loads must also run.
    policies::PolicyWorkspace ws(*p);
    std::vector<double> obs(p->obs_dim(), 0.1), act(p->act_dim());
    p->Act(obs.data(), ws, act.data());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void ReplaceDataset(hid_t file, const std::string& path, std::vector<hsize_t> dims) {
  ASSERT_GE(H5Ldelete(file, path.c_str(), H5P_DEFAULT), 0) << path;
  const hid_t space = dims.empty()
                          ? H5Screate(H5S_SCALAR)
                          : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t d = H5Dcreate2(file, path.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT,
                             H5P_DEFAULT);
  size_t n = 1;
  for (hsize_t x : dims) n *= x;
  std::vector<double> v(n, 0.5);
  if (n) H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  H5Sclose(space);
}

void ModifyDataset(hid_t file, const std::string& path,
                   const std::function<void(std::vector<double>&)>& f) {
  const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  ASSERT_GE(d, 0) << path;
  const hid_t space = H5Dget_space(d);
  std::vector<double> v(H5Sget_simple_extent_npoints(space));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  f(v);
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(d);
}

void SetIntAttr(hid_t file, const std::string& object, const std::string& name, int64_t v) {
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(a, 0) << object << " " << name;
  H5Awrite(a, H5T_NATIVE_INT64, &v);
  H5Aclose(a);
}

}  // namespace sa::testing

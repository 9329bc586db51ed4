// Helpers for policy file tests: make images, edit them with HDF5, load them.
#pragma once

#include <hdf5.h>

#include <functional>
#include <string>

#include "policies/policy.h"

namespace sa::testing {

/// A valid policy file image of a random 10-64-64-3 policy (or of `data`).
std::string ValidImage();
std::string ImageOf(const policies::PolicyData& data);

/// Writes `image` to a temporary file, opens it read-write with HDF5, applies `edit` to the file
/// id, closes, reseals the header (so only the edit is wrong) and returns the new bytes.
std::string EditImage(const std::string& image, const std::function<void(hid_t)>& edit);

/// "" if the image loads, else the InputError message. Any other exception fails the test.
std::string LoadError(const std::string& image, const std::string& name = "t.h5");

/// Replaces dataset `path` by a float64 dataset of the given shape filled with 0.5.
void ReplaceDataset(hid_t file, const std::string& path, std::vector<hsize_t> dims);
/// Reads a float64 dataset, applies `f`, writes it back.
void ModifyDataset(hid_t file, const std::string& path,
                   const std::function<void(std::vector<double>&)>& f);
/// Overwrites an int64 attribute.
void SetIntAttr(hid_t file, const std::string& object, const std::string& name, int64_t v);

std::string TempPath(const std::string& stem);
std::string ReadAll(const std::string& path);
void WriteAll(const std::string& path, const std::string& bytes);

}  // namespace sa::testing

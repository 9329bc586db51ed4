// A minimal ordered JSON value for machine-readable results (--json). Writing only.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace sa {

class Json {
 public:
  using Object = std::vector<std::pair<std::string, Json>>;
  using Array = std::vector<Json>;

  Json() : v_(nullptr) {}
  Json(std::nullptr_t) : v_(nullptr) {}
  Json(bool b) : v_(b) {}
  Json(int i) : v_(static_cast<double>(i)) {}
  Json(int64_t i) : v_(static_cast<double>(i)) {}
  Json(uint64_t i) : v_(static_cast<double>(i)) {}
  Json(double d) : v_(d) {}
  Json(const char* s) : v_(std::string(s)) {}
  Json(std::string s) : v_(std::move(s)) {}
  Json(const std::vector<double>& a);

  static Json MakeObject() { Json j; j.v_ = Object{}; return j; }
  static Json MakeArray() { Json j; j.v_ = Array{}; return j; }

  /// Object access: inserts the key if missing (keeps insertion order).
  Json& operator[](const std::string& key);
  void Push(Json value);

  /// Compact (indent < 0) or pretty-printed JSON text. Non-finite numbers become null.
  std::string Dump(int indent = 2) const;

 private:
  void DumpTo(std::string& out, int indent, int level) const;
  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> v_;
};

/// Writes `json` to `path`, or to stdout when path is "-".
void WriteJson(const std::string& path, const Json& json);

}  // namespace sa

// An ordered JSON value for machine-readable results (--json) and for reading them back (tests,
// tools). The text is written and parsed by nlohmann-json (Debian nlohmann-json3-dev), so numbers
// round-trip: integers are kept as 64-bit integers (a uint64 seed is written exactly, not as a
// double that is wrong above 2^53) and doubles are written in their shortest exact form.
#pragma once

#include <cstdint>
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
  Json(int i) : v_(static_cast<int64_t>(i)) {}
  Json(int64_t i) : v_(i) {}
  Json(uint64_t i) : v_(i) {}
  Json(double d) : v_(d) {}
  Json(const char* s) : v_(std::string(s)) {}
  Json(std::string s) : v_(std::move(s)) {}
  Json(const std::vector<double>& a);

  static Json MakeObject() { Json j; j.v_ = Object{}; return j; }
  static Json MakeArray() { Json j; j.v_ = Array{}; return j; }

  /// Object access: inserts the key if missing (keeps insertion order).
  Json& operator[](const std::string& key);
  void Push(Json value);

  /// Compact (indent < 0) or pretty-printed JSON text, keys in insertion order. Non-finite
  /// numbers become null; integers are written exactly, doubles in the shortest form that reads
  /// back to the same double.
  std::string Dump(int indent = 2) const;

  /// Parses JSON text; InputError naming `source` with the line and column of the first error.
  /// Integers stay integers (uint64 when non-negative, int64 when negative), other numbers are
  /// doubles; object keys keep their order.
  static Json Parse(const std::string& text, const std::string& source = "JSON text");

  // Reading. Type mismatches and missing keys throw InputError naming the key or the types.
  bool is_null() const { return std::holds_alternative<std::nullptr_t>(v_); }
  bool is_object() const { return std::holds_alternative<Object>(v_); }
  bool is_array() const { return std::holds_alternative<Array>(v_); }
  bool is_string() const { return std::holds_alternative<std::string>(v_); }
  bool is_number() const;
  /// The member `key` of an object, or nullptr when absent (or not an object).
  const Json* Find(const std::string& key) const;
  const Json& at(const std::string& key) const;
  const Json& at(size_t index) const;
  /// Elements of an array or members of an object; 0 for other values.
  size_t size() const;
  const Object& members() const;
  const Array& elements() const;
  bool AsBool() const;
  /// Any number as a double (integers beyond 2^53 rounded).
  double AsDouble() const;
  /// An integer exactly; InputError for a fraction or a value out of range.
  int64_t AsInt64() const;
  uint64_t AsUint64() const;
  const std::string& AsString() const;

 private:
  friend struct JsonText;  // json.cc: the conversions to and from nlohmann's value
  const char* TypeName() const;
  std::variant<std::nullptr_t, bool, int64_t, uint64_t, double, std::string, Array, Object> v_;
};

/// Writes `json` (pretty, 2 spaces, newline-terminated) to `path` atomically, or to stdout when
/// path is "-".
void WriteJson(const std::string& path, const Json& json);

/// Reads and parses a JSON file (ReadFile: bounded, refuses FIFOs and devices); InputError naming
/// the path, line and column on malformed text.
Json ReadJsonFile(const std::string& path);

}  // namespace sa

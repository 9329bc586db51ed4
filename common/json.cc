#include "common/json.h"

#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "common/config.h"

namespace sa {

using Text = nlohmann::ordered_json;  // keeps insertion order, like Json::Object

/// The conversions between Json and nlohmann's value (a friend of Json).
struct JsonText {
  static Text To(const Json& j) {
    return std::visit([](const auto& v) { return Value(v); }, j.v_);
  }
  static Json From(const Text& t);

 private:
  template <typename T>
  static Text Value(const T& v) {
    return Text(v);  // null, bool, int64, uint64, string; NaN and Inf become null when dumped
  }
  static Text Value(const Json::Array& a) {
    Text t = Text::array();
    for (const Json& e : a) t.push_back(To(e));
    return t;
  }
  static Text Value(const Json::Object& o) {
    Text t = Text::object();
    for (const auto& [k, v] : o) t[k] = To(v);
    return t;
  }
};

Json JsonText::From(const Text& t) {
  switch (t.type()) {
    case Text::value_t::null: return Json();
    case Text::value_t::boolean: return Json(t.get<bool>());
    case Text::value_t::number_integer: return Json(t.get<int64_t>());
    case Text::value_t::number_unsigned: return Json(t.get<uint64_t>());
    case Text::value_t::number_float: return Json(t.get<double>());
    case Text::value_t::string: return Json(t.get<std::string>());
    case Text::value_t::array: {
      Json a = Json::MakeArray();
      std::get<Json::Array>(a.v_).reserve(t.size());
      for (const Text& e : t) a.Push(From(e));
      return a;
    }
    case Text::value_t::object: {
      Json o = Json::MakeObject();
      // Appended directly: Parse refuses duplicate keys before this, so no lookup is needed.
      for (const auto& [k, v] : t.items()) std::get<Json::Object>(o.v_).emplace_back(k, From(v));
      return o;
    }
    default: throw InputError("JSON: a binary value is not supported");
  }
}

Json::Json(const std::vector<double>& a) : v_(Array{}) {
  auto& arr = std::get<Array>(v_);
  arr.reserve(a.size());
  for (double d : a) arr.emplace_back(d);
}

Json& Json::operator[](const std::string& key) {
  if (!is_object()) v_ = Object{};
  auto& obj = std::get<Object>(v_);
  for (auto& kv : obj)
    if (kv.first == key) return kv.second;
  obj.emplace_back(key, Json());
  return obj.back().second;
}

void Json::Push(Json value) {
  if (!is_array()) v_ = Array{};
  std::get<Array>(v_).push_back(std::move(value));
}

std::string Json::Dump(int indent) const {
  // error_handler_t::replace: a string that is not valid UTF-8 (e.g. a file name) is written with
  // U+FFFD instead of throwing.
  return JsonText::To(*this).dump(indent < 0 ? -1 : indent, ' ', false,
                                  Text::error_handler_t::replace);
}

namespace {

/// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
std::string Reason(const std::exception& e) {
  const std::string what = e.what();
  const size_t close = what.find("] ");
  if (what.rfind("[json.exception.", 0) == 0 && close != std::string::npos)
    return what.substr(close + 2);
  return what;
}

/// Refuses an object key given twice (nlohmann would keep the last silently), naming it.
struct DuplicateKeyCheck {
  const std::string& source;
  std::vector<std::vector<std::string>> open;  // keys seen in each object being parsed
  bool operator()(int depth, nlohmann::ordered_json::parse_event_t event, Text& parsed) {
    using Event = nlohmann::ordered_json::parse_event_t;
    if (event == Event::object_start) open.emplace_back();
    if (event == Event::object_end) open.pop_back();
    if (event == Event::key) {
      const std::string key = parsed.get<std::string>();
      for (const std::string& k : open.back())
        if (k == key) throw InputError(source + ": the key \"" + key + "\" is given twice in one object");
      open.back().push_back(key);
    }
    return true;
  }
};

}  // namespace

Json Json::Parse(const std::string& text, const std::string& source) {
  try {
    DuplicateKeyCheck check{source, {}};
    return JsonText::From(Text::parse(text, std::ref(check)));
  } catch (const Text::parse_error& e) {
    throw InputError(source + ": " + Reason(e));  // nlohmann's reason names the line and column
  } catch (const Text::exception& e) {
    throw InputError(source + ": " + Reason(e));
  }
}

bool Json::is_number() const {
  return std::holds_alternative<int64_t>(v_) || std::holds_alternative<uint64_t>(v_) ||
         std::holds_alternative<double>(v_);
}

const char* Json::TypeName() const {
  static const char* const kNames[] = {"null",   "a boolean", "an integer", "an integer",
                                       "a number", "a string", "an array",  "an object"};
  return kNames[v_.index()];
}

const Json* Json::Find(const std::string& key) const {
  if (!is_object()) return nullptr;
  for (const auto& kv : std::get<Object>(v_))
    if (kv.first == key) return &kv.second;
  return nullptr;
}

const Json& Json::at(const std::string& key) const {
  if (!is_object()) throw InputError(std::string("JSON: looked up \"") + key + "\" in " + TypeName());
  if (const Json* j = Find(key)) return *j;
  throw InputError("JSON: no key \"" + key + "\"");
}

const Json& Json::at(size_t index) const {
  const Array& a = elements();
  if (index >= a.size())
    throw InputError("JSON: index " + std::to_string(index) + " beyond an array of " +
                     std::to_string(a.size()));
  return a[index];
}

size_t Json::size() const {
  if (is_array()) return std::get<Array>(v_).size();
  if (is_object()) return std::get<Object>(v_).size();
  return 0;
}

const Json::Object& Json::members() const {
  if (!is_object()) throw InputError(std::string("JSON: expected an object, found ") + TypeName());
  return std::get<Object>(v_);
}

const Json::Array& Json::elements() const {
  if (!is_array()) throw InputError(std::string("JSON: expected an array, found ") + TypeName());
  return std::get<Array>(v_);
}

bool Json::AsBool() const {
  if (const bool* b = std::get_if<bool>(&v_)) return *b;
  throw InputError(std::string("JSON: expected a boolean, found ") + TypeName());
}

double Json::AsDouble() const {
  if (const double* d = std::get_if<double>(&v_)) return *d;
  if (const int64_t* i = std::get_if<int64_t>(&v_)) return static_cast<double>(*i);
  if (const uint64_t* u = std::get_if<uint64_t>(&v_)) return static_cast<double>(*u);
  throw InputError(std::string("JSON: expected a number, found ") + TypeName());
}

int64_t Json::AsInt64() const {
  if (const int64_t* i = std::get_if<int64_t>(&v_)) return *i;
  if (const uint64_t* u = std::get_if<uint64_t>(&v_)) {
    if (*u <= static_cast<uint64_t>(std::numeric_limits<int64_t>::max()))
      return static_cast<int64_t>(*u);
    throw InputError("JSON: " + std::to_string(*u) + " is beyond int64");
  }
  throw InputError(std::string("JSON: expected an integer, found ") + TypeName());
}

uint64_t Json::AsUint64() const {
  if (const uint64_t* u = std::get_if<uint64_t>(&v_)) return *u;
  if (const int64_t* i = std::get_if<int64_t>(&v_)) {
    if (*i >= 0) return static_cast<uint64_t>(*i);
    throw InputError("JSON: " + std::to_string(*i) + " is negative, expected a uint64");
  }
  throw InputError(std::string("JSON: expected an integer, found ") + TypeName());
}

const std::string& Json::AsString() const {
  if (const std::string* s = std::get_if<std::string>(&v_)) return *s;
  throw InputError(std::string("JSON: expected a string, found ") + TypeName());
}

void WriteJson(const std::string& path, const Json& json) {
  const std::string text = json.Dump(2) + "\n";
  if (path == "-") {
    std::cout << text << std::flush;
  } else {
    WriteFileAtomic(path, text);
  }
}

Json ReadJsonFile(const std::string& path) {
  return Json::Parse(ReadFile(path, "JSON file", size_t{256} << 20), path);
}

}  // namespace sa

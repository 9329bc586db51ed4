#include "common/json.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "common/config.h"

namespace sa {

Json::Json(const std::vector<double>& a) : v_(Array{}) {
  auto& arr = std::get<Array>(v_);
  for (double d : a) arr.emplace_back(d);
}

Json& Json::operator[](const std::string& key) {
  if (!std::holds_alternative<Object>(v_)) v_ = Object{};
  auto& obj = std::get<Object>(v_);
  for (auto& kv : obj)
    if (kv.first == key) return kv.second;
  obj.emplace_back(key, Json());
  return obj.back().second;
}

void Json::Push(Json value) {
  if (!std::holds_alternative<Array>(v_)) v_ = Array{};
  std::get<Array>(v_).push_back(std::move(value));
}

namespace {
void Escape(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}
void Newline(std::string& out, int indent, int level) {
  if (indent < 0) return;
  out += '\n';
  out.append(static_cast<size_t>(indent * level), ' ');
}
}  // namespace

void Json::DumpTo(std::string& out, int indent, int level) const {
  if (std::holds_alternative<std::nullptr_t>(v_)) {
    out += "null";
  } else if (auto* b = std::get_if<bool>(&v_)) {
    out += *b ? "true" : "false";
  } else if (auto* d = std::get_if<double>(&v_)) {
    if (!std::isfinite(*d)) {
      out += "null";
    } else if (*d == std::floor(*d) && std::fabs(*d) < 1e15) {
      out += std::to_string(static_cast<int64_t>(*d));
    } else {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.10g", *d);
      out += buf;
    }
  } else if (auto* s = std::get_if<std::string>(&v_)) {
    Escape(out, *s);
  } else if (auto* a = std::get_if<Array>(&v_)) {
    out += '[';
    for (size_t i = 0; i < a->size(); ++i) {
      if (i) out += ',';
      Newline(out, indent, level + 1);
      (*a)[i].DumpTo(out, indent, level + 1);
    }
    if (!a->empty()) Newline(out, indent, level);
    out += ']';
  } else if (auto* o = std::get_if<Object>(&v_)) {
    out += '{';
    for (size_t i = 0; i < o->size(); ++i) {
      if (i) out += ',';
      Newline(out, indent, level + 1);
      Escape(out, (*o)[i].first);
      out += indent < 0 ? ":" : ": ";
      (*o)[i].second.DumpTo(out, indent, level + 1);
    }
    if (!o->empty()) Newline(out, indent, level);
    out += '}';
  }
}

std::string Json::Dump(int indent) const {
  std::string out;
  DumpTo(out, indent, 0);
  return out;
}

void WriteJson(const std::string& path, const Json& json) {
  std::string text = json.Dump(2) + "\n";
  if (path == "-") {
    std::cout << text << std::flush;
  } else {
    WriteFileAtomic(path, text);
  }
}

}  // namespace sa

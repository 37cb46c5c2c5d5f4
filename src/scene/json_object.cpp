#include "scene/json_object.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "scene/field_docs.h"
#include "scene/strict_json.h"
#include "util/number_format.h"
#include "util/spec_error.h"

namespace shaker {

using nlohmann::json;

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}


std::string Range::text() const {
  bool lo_inf = std::isinf(lo), hi_inf = std::isinf(hi);
  if (lo_inf && hi_inf) return "finite";
  if (hi_inf) return std::string(lo_open ? "> " : ">= ") + format_number(lo);
  if (lo_inf) return std::string(hi_open ? "< " : "<= ") + format_number(hi);
  return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + (hi_open ? ")" : "]");
}

std::string json_type_name(const json& v) {
  if (v.is_number()) return "number";
  if (v.is_string()) return "string";
  if (v.is_boolean()) return "boolean";
  if (v.is_array()) return "array";
  if (v.is_object()) return "object";
  return "null";
}

namespace {
thread_local FieldLog* active_log = nullptr;
}

FieldLog::FieldLog() { active_log = this; }
FieldLog::~FieldLog() { active_log = nullptr; }

std::string generic_pointer(const std::string& pointer) {
  std::string out;
  std::size_t i = 0;
  while (i < pointer.size()) {
    std::size_t j = pointer.find('/', i + 1);
    if (j == std::string::npos) j = pointer.size();
    const std::string seg = pointer.substr(i, j - i);  // "/key"
    const bool index = seg.size() > 1 && seg.find_first_not_of("0123456789", 1) == std::string::npos;
    out += index ? "/[]" : seg;
    i = j;
  }
  return out;
}

FieldRecord* JsonObject::record(const std::string& key, const char* type, const std::string& range) const {
  if (!active_log) return nullptr;
  const std::string p = generic_pointer(path_of(key));
  FieldRecord& r = active_log->fields[p];
  r.pointer = p;
  r.type = type;
  if (!range.empty()) r.range = range;
  return &r;
}

JsonObject::JsonObject(const json& j, std::string path) : j_(&j), path_(std::move(path)) {
  if (!j.is_object())
    throw SpecError(path_.empty() ? "/" : path_, "expected an object, got " + json_type_name(j));
}

std::optional<double> JsonObject::number(const std::string& key, Range r) {
  known_.insert(key);
  record(key, "number", r.text());
  if (!j_->contains(key)) return std::nullopt;
  const json& v = (*j_)[key];
  if (!v.is_number())
    throw SpecError(path_of(key), "expected a number, got " + json_type_name(v) + " " + quoted_excerpt(v.dump()));
  double x = v.get<double>();
  if (!r.contains(x))
    throw SpecError(path_of(key), "must be " + r.text() + ", got " + format_number(x));
  return x;
}

double JsonObject::number(const std::string& key, Range r, double def) {
  auto v = number(key, r);
  if (FieldRecord* f = record(key, "number")) f->default_text = std::isfinite(def) ? format_number(def) : "";
  return v.value_or(def);
}

std::optional<long long> JsonObject::integer(const std::string& key, Range r) {
  known_.insert(key);
  record(key, "integer", r.text());
  if (!j_->contains(key)) return std::nullopt;
  const json& v = (*j_)[key];
  if (!v.is_number_integer() && !(v.is_number_float() && std::floor(v.get<double>()) == v.get<double>()))
    throw SpecError(path_of(key), "expected an integer, got " + json_type_name(v) + " " + quoted_excerpt(v.dump()));
  double x = v.get<double>();
  if (!r.contains(x))
    throw SpecError(path_of(key), "must be " + r.text() + ", got " + format_number(x));
  return static_cast<long long>(x);
}

long long JsonObject::integer(const std::string& key, Range r, long long def) {
  auto v = integer(key, r);
  if (FieldRecord* f = record(key, "integer")) f->default_text = std::to_string(def);
  return v.value_or(def);
}

bool JsonObject::boolean(const std::string& key, bool def) {
  known_.insert(key);
  if (FieldRecord* f = record(key, "boolean")) f->default_text = def ? "true" : "false";
  if (!j_->contains(key)) return def;
  const json& v = (*j_)[key];
  if (!v.is_boolean())
    throw SpecError(path_of(key), "expected true or false, got " + json_type_name(v) + " " + quoted_excerpt(v.dump()));
  return v.get<bool>();
}

static std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::optional<std::string> JsonObject::string(const std::string& key, const std::vector<std::string>& allowed) {
  known_.insert(key);
  if (FieldRecord* f = record(key, "string")) f->allowed = allowed;
  if (!j_->contains(key)) return std::nullopt;
  const json& v = (*j_)[key];
  if (!v.is_string())
    throw SpecError(path_of(key), "expected a string, got " + json_type_name(v) + " " + quoted_excerpt(v.dump()));
  std::string s = v.get<std::string>();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
    std::string hint = s.size() > 60 ? "" : did_you_mean(s, allowed);
    throw SpecError(path_of(key), "unknown value \"" + quoted_excerpt(s) + "\"" +
                                      (hint.empty() ? "" : "; did you mean \"" + hint + "\"?") +
                                      " (allowed: " + join(allowed) + ")");
  }
  return s;
}

std::string JsonObject::string(const std::string& key, const std::vector<std::string>& allowed,
                               const std::string& def) {
  auto v = string(key, allowed);
  if (FieldRecord* f = record(key, "string")) f->default_text = def.empty() ? "\"\"" : def;
  return v.value_or(def);
}

std::optional<JsonObject> JsonObject::object(const std::string& key) {
  known_.insert(key);
  record(key, "object");
  if (!j_->contains(key)) return std::nullopt;
  return JsonObject((*j_)[key], path_of(key));
}

const json* JsonObject::raw(const std::string& key) {
  known_.insert(key);
  if (active_log && !active_log->fields.count(generic_pointer(path_of(key)))) record(key, "any");
  if (!j_->contains(key)) return nullptr;
  return &(*j_)[key];
}

std::string JsonObject::one_of(const std::vector<std::string>& keys) {
  std::string found;
  for (const auto& k : keys) {
    if (!j_->contains(k)) continue;
    if (!found.empty())
      throw SpecError(path_of(k), "give only one of " + join(keys) + " (both \"" + found + "\" and \"" + k + "\" are set)");
    found = k;
  }
  return found;
}

void JsonObject::finish() const {
  std::vector<std::string> known(known_.begin(), known_.end());
  for (auto it = j_->begin(); it != j_->end(); ++it) {
    if (known_.count(it.key())) continue;
    // A long key is quoted cut short and gets no did-you-mean (it is no typo of a known key).
    std::string hint = it.key().size() > 60 ? "" : did_you_mean(it.key(), known);
    const std::string ref = hint.empty() ? "" : "; see docs/spec_reference.md#" + field_anchor(generic_pointer(path_of(hint)));
    throw SpecError(path_of(quoted_excerpt(it.key())), "unknown key" + (hint.empty() ? "" : "; did you mean \"" + hint + "\"?") +
                                           " (allowed here: " + join(known) + ref + ")");
  }
}

}  // namespace shaker

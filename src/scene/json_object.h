#pragma once
// Strict reader for one JSON object of a spec: typed getters with ranges, and an unknown-key
// check (with a did-you-mean) once all known keys have been read. Every error is a SpecError
// naming the JSON pointer of the offending value.

#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shaker {

/// An interval of allowed values; open or closed at either end.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  static Range positive() { return {0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range open_closed(double a, double b) { return {a, b, true, false}; }
  bool contains(double v) const;
  std::string text() const;  ///< e.g. "> 0", "in (0, 1]"
};

/// A field as the loader reads it: its JSON pointer (array indices as "[]"), type, allowed range or
/// values, and default. The loader's getters are the spec's field table: the spec reference
/// (docs/spec_reference.md) is generated from what they record.
struct FieldRecord {
  std::string pointer;
  std::string type;                  ///< "number", "integer", "boolean", "string", "object", "any"
  std::string range;                 ///< "> 0", "in [0, 1]"; empty: any finite value or not a number
  std::vector<std::string> allowed;  ///< a string's allowed values (empty: any)
  std::string default_text;          ///< the getter's default; empty: none (absent means "not set")
};

/// While one is alive, every JsonObject getter on this thread records the field it reads.
class FieldLog {
 public:
  FieldLog();
  ~FieldLog();
  FieldLog(const FieldLog&) = delete;
  FieldLog& operator=(const FieldLog&) = delete;
  std::map<std::string, FieldRecord> fields;  ///< by pointer
};

/// `pointer` with every array index replaced by "[]" ("/particles/list/3/x" -> "/particles/list/[]/x").
std::string generic_pointer(const std::string& pointer);

class JsonObject {
 public:
  /// `path` is the JSON pointer of `j` ("" for the root).
  JsonObject(const nlohmann::json& j, std::string path);

  bool has(const std::string& key) const { return j_->contains(key); }
  std::string path_of(const std::string& key) const { return path_ + "/" + key; }

  std::optional<double> number(const std::string& key, Range r);
  double number(const std::string& key, Range r, double def);
  std::optional<long long> integer(const std::string& key, Range r);
  long long integer(const std::string& key, Range r, long long def);
  bool boolean(const std::string& key, bool def);
  std::optional<std::string> string(const std::string& key, const std::vector<std::string>& allowed);
  std::string string(const std::string& key, const std::vector<std::string>& allowed, const std::string& def);
  std::optional<JsonObject> object(const std::string& key);
  /// Any JSON value (for lists and polymorphic fields); marks the key known.
  const nlohmann::json* raw(const std::string& key);

  /// At most one of `keys` may be present; returns which (or "").
  std::string one_of(const std::vector<std::string>& keys);

  /// Throws on the first key that no getter asked for.
  void finish() const;

 private:
  FieldRecord* record(const std::string& key, const char* type, const std::string& range = "") const;
  const nlohmann::json* j_;
  std::string path_;
  std::set<std::string> known_;
};

/// JSON type name for messages ("number", "string", ...).
std::string json_type_name(const nlohmann::json& v);

}  // namespace shaker

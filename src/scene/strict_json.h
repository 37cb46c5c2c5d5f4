#pragma once
// Parsing JSON text of a spec strictly: a key given twice in one object, nesting deeper than
// kMaxJsonDepth, a number beyond the range of a double and text that is not UTF-8 are SpecErrors
// naming the JSON pointer of the offending value (nlohmann alone keeps the last duplicate, nests
// without bound and throws out_of_range for 1e400).

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace shaker {

/// Deepest nesting of objects and arrays a spec may have (the deepest committed spec has 5).
inline constexpr int kMaxJsonDepth = 64;

/// Parses `text`; `where` (a file name, or "--set a.b=v") prefixes every error. A malformed text
/// rethrows nlohmann's parse_error for the caller to place (line and column).
nlohmann::json parse_strict_json(const std::string& text, const std::string& where);

/// Byte offset of the first byte of `s` that is not part of well-formed UTF-8, or npos.
std::size_t invalid_utf8_at(const std::string& s);

/// A key or value as a message may quote it: at most `max_chars` bytes, then "...", and never
/// cut inside a UTF-8 sequence.
std::string quoted_excerpt(const std::string& s, std::size_t max_chars = 60);

}  // namespace shaker

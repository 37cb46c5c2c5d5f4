#include "scene/strict_json.h"

#include <set>
#include <vector>

#include "util/spec_error.h"

namespace shaker {

using nlohmann::json;

std::size_t invalid_utf8_at(const std::string& s) {
  const auto* b = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = b[i];
    std::size_t len = 0;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte (no overlongs, no surrogates)
    if (c < 0x80) len = 1;
    else if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c == 0xE0) len = 3, lo = 0xA0;
    else if (c >= 0xE1 && c <= 0xEC) len = 3;
    else if (c == 0xED) len = 3, hi = 0x9F;
    else if (c >= 0xEE && c <= 0xEF) len = 3;
    else if (c == 0xF0) len = 4, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) len = 4;
    else if (c == 0xF4) len = 4, hi = 0x8F;
    else return i;
    if (i + len > n) return i;
    for (std::size_t k = 1; k < len; ++k) {
      const unsigned char x = b[i + k];
      if (k == 1 ? (x < lo || x > hi) : (x < 0x80 || x > 0xBF)) return i;
    }
    i += len;
  }
  return std::string::npos;
}

std::string quoted_excerpt(const std::string& s, std::size_t max_chars) {
  if (s.size() <= max_chars) return s;
  std::size_t cut = max_chars;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // not inside a sequence
  return s.substr(0, cut) + "...";
}

namespace {

/// Escapes a key for a JSON pointer (RFC 6901: ~ as ~0, / as ~1).
std::string pointer_token(const std::string& key) {
  std::string t;
  for (char c : key) t += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return t;
}

/// Where the parser is: one frame per open object or array, so that an error names the value's
/// JSON pointer.
struct Frame {
  bool array = false;
  long index = -1;              ///< an array: the element being read
  std::string key;              ///< an object: the key being read
  std::set<std::string> keys;   ///< an object: the keys read so far
};

class Tracker {
 public:
  explicit Tracker(std::string where) : where_(std::move(where)) {}

  bool on_event(int depth, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        element_begins();
        if (depth >= kMaxJsonDepth)
          throw SpecError(error_path(), "nested deeper than " + std::to_string(kMaxJsonDepth) +
                                            " levels of objects and arrays (the limit of a spec)");
        frames_.push_back(Frame{event == json::parse_event_t::array_start, -1, {}, {}});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case json::parse_event_t::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second)
          throw SpecError(error_path(), "key \"" + quoted_excerpt(f.key) +
                                            "\" given twice in one object (each key at most once)");
        break;
      }
      case json::parse_event_t::value:
        element_begins();
        break;
    }
    return true;
  }

  /// The JSON pointer of the value being read, prefixed by where the text came from.
  std::string error_path(bool pending_element = false) const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.array) {
        const long idx = f.index + (pending_element && i + 1 == frames_.size() ? 1 : 0);
        if (idx >= 0) p += "/" + std::to_string(idx);
      } else if (!f.key.empty() || !f.keys.empty()) {
        p += "/" + pointer_token(quoted_excerpt(f.key));
      }
      if (p.size() > 200) return where_ + ": " + p.substr(0, 200) + "...";
    }
    return p.empty() ? where_ : where_ + ": " + p;
  }

 private:
  void element_begins() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }

  std::string where_;
  std::vector<Frame> frames_;
};

}  // namespace

json parse_strict_json(const std::string& text, const std::string& where) {
  Tracker tracker(where);
  json::parser_callback_t cb = [&tracker](int depth, json::parse_event_t event, json& parsed) {
    return tracker.on_event(depth, event, parsed);
  };
  json j;
  try {
    j = json::parse(text, cb);
  } catch (const json::out_of_range& e) {
    // Thrown while lexing a number (406: "number overflow"), before the value's event.
    throw SpecError(tracker.error_path(true), "number beyond the range of a double (about +-1.8e308; " +
                                                  std::string(e.what()) + ")");
  }
  return j;
}

}  // namespace shaker

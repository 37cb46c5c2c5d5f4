#pragma once
// One function per stateful class lists its members, and the same function saves or restores them:
//
//   void persist(StateArchive& a) { a("t", t_); a("x", x_); a.nest("motion", [&](StateArchive& m) { ... }); }
//
// Saving fills a JSON object (written to disk as CBOR by the state file); restoring reads it back
// and throws StateError naming the member that is missing or of the wrong type or size. Vectors of
// numbers travel as raw bytes (exact: a restored double has the saved bits), scalars as JSON
// numbers (doubles are stored in full precision or as a float only where that is exact).

#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

namespace shaker {

/// A state file or archive that cannot be restored: missing member, wrong type, another version.
struct StateError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class StateArchive {
 public:
  /// An empty archive to save into.
  StateArchive() : j_(nlohmann::json::object()), saving_(true) {}
  /// An archive to restore from; `where` names it in errors ("state file x.state: native").
  StateArchive(nlohmann::json j, std::string where) : j_(std::move(j)), saving_(false), where_(std::move(where)) {}

  bool saving() const { return saving_; }
  const nlohmann::json& json() const { return j_; }
  nlohmann::json take() { return std::move(j_); }

  template <class T>
  void operator()(const char* name, T& v) {
    if (saving_) j_[name] = save_value(v);
    else load_value(at(name), v, name);
  }
  /// A vector the restoring side has already sized (an observer's begin() does): a stored one of
  /// another length is refused instead of read past.
  template <class E>
  void sized(const char* name, std::vector<E>& v) {
    const std::size_t n = v.size();
    (*this)(name, v);
    if (!saving_ && v.size() != n)
      throw StateError(where_ + ": member '" + name + "' holds " + std::to_string(v.size()) + " values, not " +
                       std::to_string(n));
  }
  /// A nested object (a member that has its own persist function).
  void nest(const char* name, const std::function<void(StateArchive&)>& f) {
    if (saving_) {
      StateArchive sub;
      f(sub);
      j_[name] = sub.take();
    } else {
      StateArchive sub(at(name), where_ + "/" + name);
      f(sub);
    }
  }

 private:
  nlohmann::json j_;
  bool saving_;
  std::string where_;

  const nlohmann::json& at(const char* name) const {
    if (!j_.is_object() || !j_.contains(name)) throw StateError(where_ + ": no member '" + name + "'");
    return j_.at(name);
  }
  [[noreturn]] void wrong(const char* name, const char* what) const {
    throw StateError(where_ + ": member '" + name + "' is not " + what);
  }

  template <class T>
  static nlohmann::json save_value(const T& v) {
    if constexpr (std::is_enum_v<T>) return static_cast<long long>(v);
    else if constexpr (std::is_same_v<T, bool> || std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) return v;
    else if constexpr (std::is_same_v<T, nlohmann::json>) return v;
    else {  // a vector of numbers: its bytes, tagged with the element size
      static_assert(std::is_arithmetic_v<typename T::value_type>, "StateArchive: vectors of numbers only");
      std::vector<std::uint8_t> bytes(v.size() * sizeof(typename T::value_type));
      if (!bytes.empty()) std::memcpy(bytes.data(), v.data(), bytes.size());
      return nlohmann::json::binary(std::move(bytes), sizeof(typename T::value_type));
    }
  }

  template <class T>
  void load_value(const nlohmann::json& j, T& v, const char* name) const {
    if constexpr (std::is_enum_v<T>) {
      if (!j.is_number_integer()) wrong(name, "an integer");
      v = static_cast<T>(j.get<long long>());
    } else if constexpr (std::is_same_v<T, bool>) {
      if (!j.is_boolean()) wrong(name, "a boolean");
      v = j.get<bool>();
    } else if constexpr (std::is_floating_point_v<T>) {
      if (!j.is_number()) wrong(name, "a number");
      v = j.get<T>();
    } else if constexpr (std::is_integral_v<T>) {
      if (!j.is_number_integer()) wrong(name, "an integer");
      v = j.get<T>();
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!j.is_string()) wrong(name, "a string");
      v = j.get<std::string>();
    } else if constexpr (std::is_same_v<T, nlohmann::json>) {
      v = j;
    } else {
      using E = typename T::value_type;
      if (!j.is_binary() || !j.get_binary().has_subtype() || j.get_binary().subtype() != sizeof(E) ||
          j.get_binary().size() % sizeof(E) != 0)
        wrong(name, "an array of the expected element size");
      const auto& b = j.get_binary();
      v.resize(b.size() / sizeof(E));
      if (!b.empty()) std::memcpy(v.data(), b.data(), b.size());
    }
  }
};

}  // namespace shaker

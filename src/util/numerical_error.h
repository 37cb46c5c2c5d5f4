#pragma once
// A numerical failure that ends a command (exit status 3), e.g. a benchmark whose backend a runtime
// guard stopped. Runs do not throw it: they record the failure in result.json.

#include <stdexcept>
#include <string>

namespace shaker {

class NumericalError : public std::runtime_error {
 public:
  explicit NumericalError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace shaker

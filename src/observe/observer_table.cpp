#include "observe/observer.h"

namespace shaker {

std::vector<std::unique_ptr<Observer>> make_observers(const Scene&) { return {}; }

}  // namespace shaker

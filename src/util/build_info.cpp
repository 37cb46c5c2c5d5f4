#include "util/build_info.h"

#include "shaker_git_describe.h"  // generated at each build (cmake/git_describe.cmake)

namespace shaker {

const char* git_describe() { return SHAKER_GIT_DESCRIBE; }

}  // namespace shaker

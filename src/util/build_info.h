#pragma once
// Which tree the binary was built from, for the records it writes.

namespace shaker {

/// `git describe --always --dirty --tags` at the last build ("unknown" outside a git checkout).
const char* git_describe();

}  // namespace shaker

#pragma once
// Outputs are written atomically: to a temporary file in the same directory, then renamed, so a
// reader never sees a partial file and an interrupted run leaves no file that looks complete. A
// failed write (a full disk, a read-only directory) throws naming the file and removes its
// temporary file.

#include <filesystem>
#include <string>

namespace shaker {

void write_file_atomic(const std::filesystem::path& file, const std::string& content);

}  // namespace shaker

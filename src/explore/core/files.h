#pragma once
// Crash-safe output: files are written to a temporary sibling and renamed into place, so a reader
// never sees a half-written file and an interrupted run never leaves one behind.
#include <string>

namespace explore {

/// Writes `content` to `path` atomically (temp file + rename). Throws InputError naming the path.
void write_file_atomic(const std::string& path, const std::string& content);

/// Creates a directory (and parents) or throws InputError naming it.
void ensure_directory(const std::string& path);

}  // namespace explore

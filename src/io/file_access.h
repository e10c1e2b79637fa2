#pragma once
// Small helpers shared by the readers: the extension that picks a format, and a whole file as
// bytes.
#include <filesystem>
#include <string>

namespace supple {

/// The path's extension in lower case, with its dot (".obj"; "" when there is none).
std::string lower_extension(const std::filesystem::path& path);

/// The whole file. Throws InputError(path, why_unreadable) when it cannot be opened.
std::string read_file_bytes(const std::filesystem::path& path, const std::string& why_unreadable = "cannot open for reading");

}  // namespace supple

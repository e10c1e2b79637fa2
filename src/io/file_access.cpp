#include "io/file_access.h"

#include <cctype>
#include <fstream>
#include <sstream>

#include "core/errors.h"

namespace supple {

std::string lower_extension(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

std::string read_file_bytes(const std::filesystem::path& path, const std::string& why_unreadable) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), why_unreadable);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace supple

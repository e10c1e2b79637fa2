#include "train/training_log.h"

#include <charconv>
#include <fstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "io/atomic_output.h"

namespace supple {

void drop_log_rows_after(const std::filesystem::path& path, std::int64_t step) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot read the training log");
  std::vector<std::string> kept;
  std::string line;
  bool dropped = false;
  for (std::size_t row = 0; std::getline(in, line); ++row) {
    if (row > 0 && !line.empty()) {
      std::int64_t s = 0;
      const auto [end, error] = std::from_chars(line.data(), line.data() + line.size(), s);
      if (error != std::errc() || end == line.data() + line.size() || *end != ',')
        throw InputError(path.string(), "row " + std::to_string(row + 1) + " does not start with a step number");
      if (s > step) {
        dropped = true;
        continue;
      }
    }
    kept.push_back(line);
  }
  if (!dropped) return;
  std::string bytes;
  for (const std::string& l : kept) bytes += l + "\n";
  write_file_atomic(path, std::move(bytes));
}

}  // namespace supple

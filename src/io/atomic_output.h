#pragma once
// All-or-nothing output: files are staged in memory, written to temporary names beside their
// targets, and renamed only once every one of them was written. A failed or interrupted run
// leaves the old files or nothing, never a half-written file.
#include <filesystem>
#include <string>
#include <vector>

namespace supple {

class AtomicOutput {
 public:
  AtomicOutput() = default;
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  ~AtomicOutput();

  /// Stages `bytes` for `path` (its directory is created on commit).
  void add(const std::filesystem::path& path, std::string bytes);

  /// Writes and renames every staged file. Throws OutputError naming the file that failed;
  /// then no staged target has been touched.
  void commit();

 private:
  struct Pending {
    std::filesystem::path target, temp;
    std::string bytes;
  };
  std::vector<Pending> pending_;
  void write_temps();
  void remove_temps() noexcept;
};

/// Writes one file atomically.
void write_file_atomic(const std::filesystem::path& path, std::string bytes);

}  // namespace supple

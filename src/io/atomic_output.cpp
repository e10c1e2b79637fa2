#include "io/atomic_output.h"

#include <unistd.h>

#include <fstream>

#include "core/errors.h"

namespace supple {

AtomicOutput::~AtomicOutput() { remove_temps(); }

void AtomicOutput::add(const std::filesystem::path& path, std::string bytes) {
  Pending p;
  p.target = path;
  p.temp = path;
  p.temp += ".tmp-" + std::to_string(::getpid());
  p.bytes = std::move(bytes);
  pending_.push_back(std::move(p));
}

void AtomicOutput::commit() {
  try {
    write_temps();
  } catch (...) {
    remove_temps();
    throw;
  }
  for (const Pending& p : pending_) {
    std::error_code ec;
    std::filesystem::rename(p.temp, p.target, ec);
    if (ec) {
      remove_temps();
      throw OutputError(p.target.string(), "cannot rename into place: " + ec.message());
    }
  }
  pending_.clear();
}

void AtomicOutput::write_temps() {
  for (const Pending& p : pending_) {
    std::error_code ec;
    const auto dir = p.target.parent_path();
    if (!dir.empty()) {
      std::filesystem::create_directories(dir, ec);
      if (ec) throw OutputError(dir.string(), "cannot create directory: " + ec.message());
    }
    std::ofstream out(p.temp, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError(p.target.string(), "cannot open for writing");
    out.write(p.bytes.data(), std::streamsize(p.bytes.size()));
    out.close();
    if (!out) throw OutputError(p.target.string(), "write failed (disk full?)");
  }
}

void AtomicOutput::remove_temps() noexcept {
  for (const Pending& p : pending_) {
    std::error_code ec;
    std::filesystem::remove(p.temp, ec);
  }
}

void write_file_atomic(const std::filesystem::path& path, std::string bytes) {
  AtomicOutput out;
  out.add(path, std::move(bytes));
  out.commit();
}

}  // namespace supple

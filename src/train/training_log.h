#pragma once
// The CSV log of a training run (`<module>_log.csv`: a header, then one row per logged step,
// the step first). A run resumes from its last checkpoint, so the rows an interrupted run wrote
// after that checkpoint are dropped before the resumed run appends its own: every step appears
// once, as the run that produced the weights logged it.

#include <cstdint>
#include <filesystem>

namespace supple {

/// Rewrites the log at `path` without its rows past `step` (the header and every row up to and
/// including it kept, byte for byte); leaves the file untouched when none is past it. Throws
/// InputError naming the file when it cannot be read or a row does not start with a step
/// number, OutputError when it cannot be rewritten (the old log then stays as it was).
void drop_log_rows_after(const std::filesystem::path& path, std::int64_t step);

}  // namespace supple

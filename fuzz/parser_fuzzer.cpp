// libFuzzer harness of one input parser. The build picks the parser with SUPPLE_FUZZ_PARSER
// (1: mesh reader, 2: point-cloud reader, 3: skeleton JSON, 4: model description, 5: weight
// file) and, for the file readers, the extension the input bytes are written under
// (SUPPLE_FUZZ_EXTENSION). An InputError is the expected answer to bad bytes; any other exception,
// a crash, a leak, undefined behaviour (ASan + UBSan), a timeout or an allocation over
// libFuzzer's RSS limit is a finding.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.h"
#include "io/mesh_reader.h"
#include "io/model_description.h"
#include "io/point_cloud_reader.h"
#include "io/skeleton_json.h"
#include "io/weight_file.h"

namespace {

/// The file one fuzzing process writes its inputs to (the readers take paths).
const std::filesystem::path& scratch_file() {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("supple-fuzz-" + std::to_string(::getpid()) + SUPPLE_FUZZ_EXTENSION);
  return path;
}

[[maybe_unused]] void write_scratch(const std::string& bytes) {
  std::ofstream out(scratch_file(), std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  // limits small enough that an accepted input stays far below libFuzzer's RSS limit
  constexpr std::size_t kVertices = 1'000'000, kFaces = 2'000'000, kFileBytes = 16u << 20;
  try {
#if SUPPLE_FUZZ_PARSER == 1
    write_scratch(bytes);
    supple::read_mesh_asset(scratch_file(), {kFileBytes, kVertices, kFaces});
#elif SUPPLE_FUZZ_PARSER == 2
    write_scratch(bytes);
    supple::read_point_cloud(scratch_file(), {kFileBytes, kVertices});
#elif SUPPLE_FUZZ_PARSER == 3
    supple::parse_skeleton_json(bytes, "input");
#elif SUPPLE_FUZZ_PARSER == 4
    supple::parse_model_description(bytes, "input");
#elif SUPPLE_FUZZ_PARSER == 5
    supple::decode_weight_file(bytes, "input");
#else
#error "SUPPLE_FUZZ_PARSER must be 1 to 5"
#endif
  } catch (const supple::InputError&) {
  }
  return 0;
}

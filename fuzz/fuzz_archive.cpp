// Fuzzes archive files (qd::load_archive): the input is written to a scratch file and loaded; it
// must load or throw safeite::Error (IoError for corrupt, truncated or foreign files). A file that
// loads must also rebuild its MAP-Elites state if it is a checkpoint. Seeds: small valid maps and
// checkpoints, so that mutations reach the schema and digest checks behind the HDF5 layer.
// Note: HDF5 1.10 itself is not built with sanitizers; a crash inside libhdf5 on a malformed file
// is reported as a finding against HDF5 (docs/reliability.md).
#include <cstdint>
#include <string>

#include "fuzz_util.hpp"
#include "safeite/core/error.hpp"
#include "safeite/qd/archive_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safeite;
  const std::string path = fuzz::write_input(fuzz::scratch_dir("archive") / "map.h5", data, size);
  try {
    qd::ArchiveFile file = qd::load_archive(path);
    if (file.is_checkpoint()) qd::resume_map_elites(std::move(file));
  } catch (const Error&) {
  }
  return 0;
}

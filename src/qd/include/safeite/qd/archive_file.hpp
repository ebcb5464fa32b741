#pragma once
// Archive files: an archive (grid or CVT), its metadata and (for checkpoints) the MAP-Elites state, in an
// HDF5 file with the versioned schema of docs/archive-format.md. Writes are atomic (temp file,
// fsync, rename); loads validate everything and throw IoError on a corrupt, truncated, foreign or
// newer-version file instead of loading it.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>

#include "safeite/qd/archive.hpp"
#include "safeite/qd/map_elites.hpp"

namespace safeite::qd {

inline constexpr const char* kArchiveFormat = "safe-ite-map";
// Version 4 (the /emitters group: emitters' config and state) is written for checkpoints with
// emitters, version 3 (archive type, CVT centroids) for every other file; versions 2
// (fixed-length strings, grids only) to 4 are read; version 1 files are converted by
// scripts/convert_archive_v1.py (docs/archive-format.md).
inline constexpr int kArchiveFormatVersion = 4;
inline constexpr int kArchiveFormatVersionWithoutEmitters = 3;
inline constexpr int kOldestReadFormatVersion = 2;

// A free-form metadata value: a number or a string.
using MetadataValue = std::variant<double, std::string>;

struct ArchiveMetadata {
  std::string config_yaml;       // the resolved configuration of the run, as YAML text
  std::string robot_model_hash;  // e.g. io::hex64(io::fnv1a64(model xml)); empty if none
  std::uint64_t seed = 0;
  std::uint64_t evaluations = 0;          // save_checkpoint fills it from the MAP-Elites state
  std::uint64_t invalid_evaluations = 0;  // idem
  std::string software_version;           // written as safeite::kVersion by every save; read back on load
  std::string created_utc;                // written by every save ("2026-12-13T01:02:03Z"); read back on load
  // Caller-defined key -> number or string (e.g. "safety_threshold" -> 1.63). Keys: non-empty,
  // no '/' or '.'; numbers finite.
  std::map<std::string, MetadataValue> extra;

  bool has_number(const std::string& key) const;
  // Throws InvalidArgument if the key is missing or not a number.
  double number(const std::string& key) const;
};

struct ArchiveFile {
  Archive archive;
  ArchiveMetadata metadata;
  // Present in checkpoints (files written by save_checkpoint).
  std::optional<MapElitesConfig> map_elites_config;
  std::optional<MapElitesState> map_elites_state;
  // Present in checkpoints of runs with emitters (format version 4).
  std::optional<EmitterCheckpoint> emitter_state;

  bool is_checkpoint() const { return map_elites_state.has_value(); }
};

// Writes archive + metadata to `path` atomically. Throws IoError (file system, HDF5) or
// InvalidArgument (bad extra metadata).
void save_archive(const std::string& path, const Archive& archive, const ArchiveMetadata& metadata);

// Writes a checkpoint: the archive, the metadata (evaluations and invalid_evaluations taken from
// `map_elites`) and the MAP-Elites config and state. Must be called between tell() and ask().
// A checkpoint is also a complete map: `map show` and load_archive read it.
void save_checkpoint(const std::string& path, const MapElites& map_elites, ArchiveMetadata metadata);

// Reads and validates a file written by save_archive or save_checkpoint.
ArchiveFile load_archive(const std::string& path);

// Rebuilds the MAP-Elites object of a checkpoint, ready to continue exactly where it stopped.
// Throws IoError if `file` holds no MAP-Elites state (a plain archive).
MapElites resume_map_elites(ArchiveFile file);

}  // namespace safeite::qd

#pragma once
/// Checkpoint files: a versioned, checksummed envelope around an Archive payload, written
/// atomically (temporary file, fsync, rename, fsync of the folder) so that a crash while
/// writing never damages the newest complete checkpoint.
///
/// Layout (native byte order, recorded by the byte-order mark):
///   8 bytes  magic "PNDLCKPT"
///   u32      format version (checkpoint_format_version)
///   u32      byte-order mark 0x01020304
///   u64      payload size (bytes)
///   u64      FNV-1a 64 of the payload
///   payload
#include "core/archive.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace pendular::io {

/// Version of the checkpoint layout; bumped whenever what a checkpoint holds changes
/// (2: the recorder's count of rows deferred out of transients; 3: the pair load's half
/// overlap, one cache line per pair, and the bridges' force at contact; 4: the energy ledger;
/// 5: the walls' material and the Poisson ratio in the contact parameters; 6: the loading
/// stages' direction, cycles and mean stress, the recorder's downward strain mark and K0;
/// 11: the periodic cell, its pairs' images and the neighbour list's cell at the last build;
/// 12: the pairs' rolling moments only when a law with rolling resistance tracks them).
inline constexpr std::uint32_t checkpoint_format_version = 12;

/// Writes to `path` atomically the payload that `fill` puts into the writer it is given,
/// streamed to the file as it is written (its size and checksum go into the header at the
/// end): a checkpoint never holds a second copy of the simulation in memory. Throws
/// OutputError naming the file on I/O failure (disk full, file size limit), after removing
/// the incomplete temporary file: `path` and every other checkpoint are then as they were.
void write_checkpoint_file(const std::filesystem::path& path,
                           const std::function<void(core::ArchiveWriter&)>& fill);
/// The same for a payload already in memory.
void write_checkpoint_file(const std::filesystem::path& path, const std::vector<char>& payload);

/// Reads and verifies a checkpoint; returns the payload. Throws InputError ("--resume") with
/// a clear message for a file that is not a checkpoint, has another format version or byte
/// order, is truncated or fails its checksum.
std::vector<char> read_checkpoint_file(const std::filesystem::path& path);

/// Name of the checkpoint of a step in OUTDIR: checkpoint_<step, 12 digits>.pndl.
std::filesystem::path checkpoint_path(const std::filesystem::path& outdir, long step);

/// Checkpoints in OUTDIR, newest (highest step) first.
std::vector<std::filesystem::path> list_checkpoints(const std::filesystem::path& outdir);

/// Deletes all but the `keep` newest checkpoints.
void prune_checkpoints(const std::filesystem::path& outdir, long keep);

} // namespace pendular::io

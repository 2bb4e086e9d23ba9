#pragma once
// Size limits of the input files (docs/bad_inputs.md, "Nesting and size limits"): checked before
// a reader reads, so that no input holds the process for minutes or fills its memory.
#include <cstdint>
#include <string>

namespace ftsim::paths {

/// Size limit of a text input (tracks, CSV records, grids, point files, gauge records): 1 GiB.
/// XML files have their own, smaller one (io::kXmlMaxBytes).
inline constexpr std::uintmax_t kMaxTextInputBytes = std::uintmax_t{1} << 30;
/// InputError "<path>: the file is N bytes: more than the M bytes ftsim reads from such a file
/// (file size limit)" when `path` is a regular file larger than max_bytes; nothing otherwise (a
/// missing file is the reader's own error).
void check_input_size(const std::string& path, std::uintmax_t max_bytes = kMaxTextInputBytes);
/// The whole file, read up to one byte past max_bytes (a FIFO or a device has no size to ask
/// for): InputError "cannot open file" (with `element`) or the size limit's.
std::string read_input_file(const std::string& path, std::uintmax_t max_bytes = kMaxTextInputBytes,
                            const std::string& element = "");
}  // namespace ftsim::paths

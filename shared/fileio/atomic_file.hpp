// Writing a file whole or not at all: the bytes go to a temporary file beside the target, which is flushed to
// disk (fsync) and renamed over the target, and the directory is synced so the rename itself survives a power
// cut. A crash or a full disk at any point leaves either the old file or the new one, never a torn one.
#pragma once

#include <string>
#include <string_view>

namespace ildvs::fileio {

// Throws std::runtime_error naming `path` and the system's reason; the previous file is then untouched and
// the temporary removed. `mode` is the new file's permission bits (less the umask); 0600 for a private key,
// which then is never readable by others, not even for the moment before a chmod.
void write_file_atomically(const std::string& path, std::string_view bytes, unsigned mode = 0644);

}  // namespace ildvs::fileio

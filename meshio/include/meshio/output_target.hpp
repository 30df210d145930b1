#pragma once
// What a command may write over. `-o` must name a regular file (or a new one) in an existing
// directory; never a device, FIFO, directory or socket (as root, replacing /dev/full by a regular
// file would break the system), never one of the command's own input files, and a read-only file
// only with --force. Checked before any work starts; the error says why.

#include <filesystem>
#include <vector>

namespace wvbi {

// Throws std::runtime_error ("cannot write 'PATH': REASON") if `target` is not acceptable.
void check_output_target(const std::filesystem::path& target,
                         const std::vector<std::filesystem::path>& inputs, bool force);

}  // namespace wvbi

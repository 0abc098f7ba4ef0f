#pragma once
// Writing an output file so that nothing is lost or overwritten by surprise:
// - a regular file (or a new one) is replaced atomically: the text goes to a temporary file
//   with a unique name in the same folder, which is renamed over the target only once it is
//   complete, so a failed write leaves the old file as it was; the new file keeps the old
//   one's permissions (a new file gets the usual 0666 less the umask);
// - a symbolic link is followed: its target is replaced, the link stays a link;
// - anything else that exists (a device such as /dev/null or /dev/stdout, a FIFO) is written
//   in place, never replaced;
// - a folder is an error.
// Every error names the path the user gave.
#include <string>

namespace mapf {

/// Throws InputError(path, 0, why) when `path` cannot be written: it is a folder, its folder
/// does not exist or is not writable. Lets a command refuse bad outputs before it works.
void checkOutputPath(const std::string& path);

/// Writes `text` to `path` as described above; throws InputError(path, 0, why) on failure.
void writeOutputFile(const std::string& path, const std::string& text);

}  // namespace mapf

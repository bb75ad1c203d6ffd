#pragma once
// Reading input files the same way in every verb: a directory or an unreadable path is one
// clear line naming the flag (the bytes quoted in messages are escaped by InputError itself).

#include <string>

namespace sensepath::experiments {

/// The bytes of a regular file; throws InputError "<what>: '<path>' is a directory" or
/// "<what>: cannot read '<path>'".
std::string ReadTextFile(const std::string& path, const std::string& what);

/// Throws as ReadTextFile would, without reading (for readers that take a path).
void RequireReadableFile(const std::string& path, const std::string& what);

}  // namespace sensepath::experiments

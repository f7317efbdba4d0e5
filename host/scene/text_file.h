// Reading scene files and resolving the paths written inside them.
#pragma once

#include <string>
#include <string_view>

namespace luz {

// The whole file as bytes. Throws UserError "PATH: cannot read: <reason>" when it is missing,
// unreadable, not a regular file (a directory, a FIFO, /dev/zero: nothing that could hang or
// never end) or larger than limits::kMaxFileBytes.
std::string read_text_file(const std::string& path);

// The text without a leading UTF-8 byte-order mark (EF BB BF), which Windows editors and some
// exporters write: the readers would otherwise take it for part of the first keyword. Line
// numbers are unaffected (the mark is on line 1).
std::string_view without_utf8_bom(std::string_view text);

// The folder part of a path ("" for a bare file name).
std::string parent_folder(const std::string& path);

// `relative` resolved against `base_dir` (absolute paths are kept as they are). base_dir is the
// folder of the scene file as the user named it, so a scene given as a relative path has its
// own relative paths resolved the same way the user's shell resolved the scene's.
std::string resolve_path(const std::string& base_dir, const std::string& relative);

// Throws UserError like read_text_file when `path` is not a readable regular file; for files
// that a library (OpenImageIO) opens itself.
void require_regular_file(const std::string& path, const std::string& what_for);

}  // namespace luz

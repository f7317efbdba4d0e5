// Writing a file so that nobody ever sees half of it: the bytes go to a temporary file in the
// target's folder, which is renamed over the target once complete. A crash, a kill or a failed
// write mid-way leaves the old file whole (and at worst a hidden temporary file beside it).
//   luz::ReplacingFile f("out.png");
//   write_whatever(f.temp_path());   // throws: the destructor removes the temporary file
//   f.commit();                      // now out.png is the new file
#pragma once

#include <string>

namespace luz {

class ReplacingFile {
public:
    // Names the temporary file (".<name>.luz-tmp-<pid>-<n><extension>" beside the target: the
    // extension stays, for writers that choose the format by it). A symlink is followed, so the
    // file it points to is replaced, not the link. A target that exists and is not a regular file
    // (a device, a FIFO) cannot be renamed over: it is written directly. Creates the temporary
    // file; a UserError naming the target when its folder takes no new file.
    explicit ReplacingFile(const std::string& target);
    ~ReplacingFile();
    ReplacingFile(const ReplacingFile&) = delete;
    ReplacingFile& operator=(const ReplacingFile&) = delete;

    // Where to write the new contents.
    const std::string& temp_path() const { return temp_; }

    // Gives the temporary file the old file's permissions (a new file keeps the umask's) and
    // renames it over the target. Throws UserError naming the target when the rename fails.
    void commit();

private:
    std::string name_;    // as given, for messages
    std::string target_;  // the file replaced (a symlink's destination)
    std::string temp_;
    bool direct_ = false;
    bool committed_ = false;
};

// Removes the temporary file of a write in progress, if any: for a signal handler that is about
// to end the process (async-signal-safe: one unlink).
void remove_unfinished_file() noexcept;

}  // namespace luz

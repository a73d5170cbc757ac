#pragma once
// Files under their final name are never half-written (DESIGN 3): write "<path>.tmp", then
// rename over the final name on commit(). A file not committed is removed when destroyed.
#include <fstream>
#include <string>
#include <string_view>

namespace granpress::io {

class AtomicFile {
public:
    explicit AtomicFile(std::string path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ostream& stream() { return out_; }
    // Flushes, checks for write errors and renames into place; InputError on failure.
    void commit();
    // Keeps what was written under "<path>.partial" (an interrupted run), instead of the final name.
    void commit_partial();
    const std::string& path() const { return path_; }

private:
    std::string path_, temporary_;
    std::ofstream out_;
    bool done_ = false;
};

// Whole-file convenience.
void write_file_atomically(const std::string& path, const std::string& content);

// The same, and on the disk before the rename (fsync of the file, then of its directory): for a
// file that a later run trusts, such as a checkpoint. The old file under `path` stays whole until
// the new one replaces it, whenever the process is killed; InputError naming the path on failure.
void write_file_durably(const std::string& path, std::string_view content);

}  // namespace granpress::io

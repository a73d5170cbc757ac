#include "granpress/io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "granpress/core/error.hpp"

namespace granpress::io {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temporary_(path_ + ".tmp") {
    const auto parent = std::filesystem::path(path_).parent_path();
    std::error_code ec;
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    out_.open(temporary_, std::ios::binary | std::ios::trunc);
    if (!out_) throw InputError(fmt::format("{}: cannot write (check the directory exists and is writable)", path_));
    out_.precision(17);
}

AtomicFile::~AtomicFile() {
    if (!done_) {
        out_.close();
        std::remove(temporary_.c_str());
    }
}

void AtomicFile::commit() {
    out_.flush();
    if (!out_) throw InputError(fmt::format("{}: write failed (disk full?)", path_));
    out_.close();
    if (std::rename(temporary_.c_str(), path_.c_str()) != 0)
        throw InputError(fmt::format("{}: cannot rename {} into place", path_, temporary_));
    done_ = true;
}

void AtomicFile::commit_partial() {
    out_.flush();
    out_.close();
    const std::string partial = path_ + ".partial";
    std::rename(temporary_.c_str(), partial.c_str());
    done_ = true;
}

void write_file_atomically(const std::string& path, const std::string& content) {
    AtomicFile file(path);
    file.stream() << content;
    file.commit();
}

namespace {

// Closes the descriptor on every path out, and removes the temporary unless it was renamed.
struct TemporaryFile {
    std::string path;
    int fd = -1;
    bool renamed = false;
    ~TemporaryFile() {
        if (fd >= 0) ::close(fd);
        if (!renamed) std::remove(path.c_str());
    }
};

[[noreturn]] void fail(const std::string& path, const char* what) {
    throw InputError(fmt::format("{}: {} ({})", path, what, std::strerror(errno)));
}

}  // namespace

void write_file_durably(const std::string& path, std::string_view content) {
    const auto parent = std::filesystem::path(path).parent_path();
    TemporaryFile tmp{path + ".tmp"};
    tmp.fd = ::open(tmp.path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (tmp.fd < 0) fail(path, "cannot write (check the directory exists and is writable)");
    for (std::size_t done = 0; done < content.size();) {
        const ssize_t n = ::write(tmp.fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail(path, "write failed (disk full?)");
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(tmp.fd) != 0) fail(path, "fsync failed");
    if (::close(tmp.fd) != 0) {
        tmp.fd = -1;
        fail(path, "write failed on close");
    }
    tmp.fd = -1;
    if (std::rename(tmp.path.c_str(), path.c_str()) != 0) fail(path, "cannot rename the temporary file into place");
    tmp.renamed = true;
    // The rename itself is on the disk only once the directory is.
    const int dir = ::open(parent.empty() ? "." : parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

}  // namespace granpress::io

#include "granpress/io/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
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

}  // namespace granpress::io

#pragma once
// Description
//     A text table a run appends rows to (function objects, free-body records): written as
//     a stream, and flush() fails with a message naming the file when a row could not be
//     written (a full disk, a file size limit) instead of leaving a silent error state.
//     openTable makes its folders and writes the "# run <id>" line every table starts with.

#include "case/Case.hpp"
#include "core/Error.hpp"
#include "core/RunId.hpp"

#include <filesystem>
#include <fstream>
#include <string>

namespace sph {

class TableFile {
public:
    //- One that writes nothing (a dry run's)
    TableFile() = default;
    explicit TableFile(const std::filesystem::path& path) : stream_(path), path_(path) {
        if (!stream_) fail("cannot write " + path_.string());
    }
    template <class T>
    TableFile& operator<<(const T& value) {
        if (!path_.empty()) stream_ << value;
        return *this;
    }
    void precision(int digits) { stream_.precision(digits); }
    //- Write out what is buffered; fail, naming the file, if it did not all go
    void flush() {
        if (path_.empty()) return;
        stream_.flush();
        if (!stream_) fail("cannot write " + path_.string() + " (disk full or file size limit?)");
    }
    const std::filesystem::path& path() const { return path_; }

private:
    std::ofstream stream_;
    std::filesystem::path path_;
};

//- A table at path, its folders made and its first line "# run <id>"; in a check-only case
//  (sphSolve -dryRun) one that writes nothing
inline TableFile openTable(const Case& c, const std::filesystem::path& path) {
    if (c.checkOnly()) return TableFile();
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) fail("cannot create " + path.parent_path().string() + ": " + ec.message());
    TableFile out(path);
    out << "# run " << runId() << "\n";
    return out;
}

}  // namespace sph

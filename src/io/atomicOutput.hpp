/*---------------------------------------------------------------------------*\
    atomicOutput.hpp -- an output file that is either complete or absent
    (header-only, C++17, POSIX)

Description
    AtomicOutput writes to a temporary file next to the target and renames
    it over the target at commit(), so that a failure never leaves a
    half-written result that looks complete, and never touches an existing
    file.  Path "-" writes to stdout.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace io
{

//- Output file written atomically (or stdout for path "-")
class AtomicOutput
{
public:
    explicit AtomicOutput(const std::string& path)
    :
        path_(path)
    {
        if (path_ == "-")
        {
            file_ = stdout;
            return;
        }
        const auto slash = path_.rfind('/');
        const std::string dir = slash == std::string::npos ? "." : path_.substr(0, slash + 1);
        const std::string base = slash == std::string::npos ? path_ : path_.substr(slash + 1);
        if (base.empty())
        {
            throw std::runtime_error("output '" + path_ + "' is a directory name");
        }
        // Same directory as the target, so that rename() is atomic
        tmpPath_ = (slash == std::string::npos ? "" : dir) + "." + base + ".tmp.XXXXXX";
        std::vector<char> templ(tmpPath_.begin(), tmpPath_.end());
        templ.push_back('\0');
        const int fd = ::mkstemp(templ.data());
        if (fd < 0)
        {
            throw std::runtime_error
            (
                "cannot create a temporary file in '" + dir + "' for '" + path_
              + "': " + std::strerror(errno)
            );
        }
        tmpPath_ = templ.data();
        // mkstemp makes it 0600; give the file the usual 0666 & ~umask
        const mode_t mask = ::umask(0);
        ::umask(mask);
        ::fchmod(fd, 0666 & ~mask);
        file_ = ::fdopen(fd, "w");
        if (!file_)
        {
            ::close(fd);
            ::unlink(tmpPath_.c_str());
            throw std::runtime_error("cannot open '" + tmpPath_ + "': " + std::strerror(errno));
        }
    }

    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;

    //- Without commit() the temporary file is removed, the target untouched
    ~AtomicOutput()
    {
        if (file_ && file_ != stdout)
        {
            std::fclose(file_);
            ::unlink(tmpPath_.c_str());
        }
    }

    void write(const std::string& text)
    {
        if (std::fwrite(text.data(), 1, text.size(), file_) != text.size())
        {
            throw std::runtime_error("cannot write '" + path_ + "': " + std::strerror(errno));
        }
    }

    void commit()
    {
        if (file_ == stdout)
        {
            if (std::fflush(stdout) != 0)
            {
                throw std::runtime_error("cannot write to stdout");
            }
            return;
        }
        FILE* f = file_;
        file_ = nullptr;
        const bool ok = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
        const bool closed = std::fclose(f) == 0;
        if (!ok || !closed || std::rename(tmpPath_.c_str(), path_.c_str()) != 0)
        {
            const std::string why = std::strerror(errno);
            ::unlink(tmpPath_.c_str());
            throw std::runtime_error("cannot write '" + path_ + "': " + why);
        }
    }

private:
    std::string path_;
    std::string tmpPath_;
    FILE* file_ = nullptr;
};

} // namespace io

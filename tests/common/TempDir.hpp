/*---------------------------------------------------------------------------*\
    TempDir.hpp -- the tests' one temporary directory: a fresh directory
    <tmp>/<tag>.XXXXXX (mkdtemp: unique even when several test processes
    run at once), removed with everything in it at the end of the scope.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace testSupport
{

class TempDir
{
public:
    explicit TempDir(const std::string& tag = "test")
    {
        std::string t = (std::filesystem::temp_directory_path()
                         / (tag + ".XXXXXX")).string();
        if (!::mkdtemp(t.data()))
        {
            throw std::runtime_error("mkdtemp failed for " + t);
        }
        path_ = t;
    }
    ~TempDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }

    //- Path of a file in the directory
    std::string file(const std::string& name) const
    {
        return (path_ / name).string();
    }
    std::string operator/(const std::string& name) const { return file(name); }

private:
    std::filesystem::path path_;
};

} // namespace testSupport

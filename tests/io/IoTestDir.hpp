/*---------------------------------------------------------------------------*\
    IoTestDir.hpp -- a fresh temporary directory for one test (mkdtemp),
    removed with everything in it at the end of the test.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace ioTest
{

class TempDir
{
public:
    TempDir()
    {
        std::string t = (std::filesystem::temp_directory_path()
                         / "ioTest.XXXXXX").string();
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
    std::string operator/(const std::string& name) const
    {
        return (path_ / name).string();
    }

private:
    std::filesystem::path path_;
};

} // namespace ioTest

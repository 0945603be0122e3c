/*---------------------------------------------------------------------------*\
    fuzzSupport.hpp -- what the harnesses share: the fuzzed bytes as text,
    and one temporary directory per process for the readers that take a
    path (the directory is removed at exit).
\*---------------------------------------------------------------------------*/
#pragma once

#include "../common/TempDir.hpp"

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fuzz
{

inline std::string text(const std::uint8_t* data, std::size_t size)
{
    return std::string(reinterpret_cast<const char*>(data), size);
}

//- The process's temporary directory
inline const testSupport::TempDir& tempDir()
{
    static const testSupport::TempDir dir("cfdDemFuzz");
    return dir;
}

//- Writes bytes to name in tempDir(); returns its path
inline std::string writeTemp(const std::string& name, const std::string& bytes)
{
    const std::string path = tempDir().file(name);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    return path;
}

} // namespace fuzz

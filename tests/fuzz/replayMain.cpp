/*---------------------------------------------------------------------------*\
    replayMain.cpp -- runs a libFuzzer harness without libFuzzer: every file
    named on the command line (or found in a directory named there) is read
    and passed once to LLVMFuzzerTestOneInput, in sorted order.  Built with
    every harness in the normal build so that the committed corpus and the
    regression inputs run in ctest (fuzz.<harness>.corpusReplay).  A crash,
    a sanitizer report or an unexpected exception ends the process
    abnormally; no input at all is an error (a replay that tests nothing).
\*---------------------------------------------------------------------------*/
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));

int main(int argc, char** argv)
{
    namespace fs = std::filesystem;
    if (LLVMFuzzerInitialize)
    {
        LLVMFuzzerInitialize(&argc, &argv);
    }
    std::vector<fs::path> files;
    for (int a = 1; a < argc; ++a)
    {
        const fs::path p(argv[a]);
        if (fs::is_directory(p))
        {
            for (const auto& e : fs::directory_iterator(p))
            {
                if (e.is_regular_file()) { files.push_back(e.path()); }
            }
        }
        else if (fs::is_regular_file(p))
        {
            files.push_back(p);
        }
        else
        {
            std::fprintf(stderr, "replay: %s: no such file or directory\n", argv[a]);
            return 2;
        }
    }
    if (files.empty())
    {
        std::fprintf(stderr, "replay: no inputs\n");
        return 2;
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files)
    {
        std::ifstream in(f, std::ios::binary);
        const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                      std::istreambuf_iterator<char>());
        LLVMFuzzerTestOneInput
        (
            reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()
        );
    }
    std::printf("replay: %zu inputs, no crash\n", files.size());
    return 0;
}

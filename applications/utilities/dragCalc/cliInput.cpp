/*---------------------------------------------------------------------------*\
    cliInput.cpp -- dragCalc: file reading and writing (see cliInput.hpp)
\*---------------------------------------------------------------------------*/

#include "cliInput.hpp"

#include "atomicOutput.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

namespace dragCalc
{

std::string readFile(const std::string& path)
{
    std::ostringstream ss;
    if (path == "-")
    {
        ss << std::cin.rdbuf();
        return ss.str();
    }
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        throw InputError(path + ": cannot open for reading");
    }
    ss << in.rdbuf();
    if (in.bad())
    {
        throw InputError(path + ": read error");
    }
    return ss.str();
}


std::string displayName(const std::string& path)
{
    return path == "-" ? "<stdin>" : path;
}


InputError atLine(const std::string& file, std::size_t line, const std::string& msg)
{
    return InputError(displayName(file) + ":" + std::to_string(line) + ": " + msg);
}


void writeAtomically(const std::string& path, const std::string& text)
{
    try
    {
        io::AtomicOutput f(path);
        f.write(text);
        f.commit();
    }
    catch (const std::runtime_error& ex)
    {
        throw InputError(ex.what());
    }
}

} // namespace dragCalc

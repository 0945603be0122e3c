/*---------------------------------------------------------------------------*\
    cliInput.hpp -- dragCalc: the two error kinds of the command line and
    the reading and writing of its files (C++17, framework-free)

Description
    UsageError (exit 2) and InputError (exit 1) are caught in main and
    printed as 'dragCalc: error: ...'.  readFile() reads a whole file or
    stdin ('-'); atLine() names the file and line of a data error;
    writeAtomically() writes an output file all or nothing.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace dragCalc
{

//- Usage error (exit 2), input-data error (exit 1)
struct UsageError : std::runtime_error { using std::runtime_error::runtime_error; };
struct InputError : std::runtime_error { using std::runtime_error::runtime_error; };

//- The whole file ('-': stdin); InputError if it cannot be read
std::string readFile(const std::string& path);

//- path, or "<stdin>" for '-'
std::string displayName(const std::string& path);

//- "file:line: message"
InputError atLine(const std::string& file, std::size_t line, const std::string& msg);

//- Write text to path ('-': stdout) all or nothing (io::AtomicOutput);
//  InputError on failure
void writeAtomically(const std::string& path, const std::string& text);

} // namespace dragCalc

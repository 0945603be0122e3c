/*---------------------------------------------------------------------------*\
    csvReader.hpp -- the project's small, strict CSV reader (header-only, C++17)

Description
    parseCsv(text) is a pure function from the text of a file to a table
    (header + rows of cell texts, each row with its 1-based line number), so
    that it can be unit-tested without files.  Deliberately strict, because
    a silently misread cell is worse than an error:
      - separator ',' only; no quoting: a '"' anywhere is an error (cells
        of this tool are numbers and plain labels)
      - spaces and tabs around a cell are trimmed; CRLF and a UTF-8 BOM
        (as written by spreadsheets) are accepted
      - the first non-blank line is the header: names non-empty and unique
      - every row has exactly as many cells as the header
      - blank lines are skipped (but counted for line numbers)
      - a file with no header line is an error
    CsvOptions relax two rules for readers that need it (the lbmImb2D
    particle file): comment lines, and files without a header whose
    columns are then named by a fixed list.
    readCsvFile(path) reads and parses a file, refusing what is not a
    regular non-empty file; its errors name the file ("path:line: ...").
    parseNumber(text) reads a cell as a finite double (locale-independent),
    the whole cell or nothing.
    Errors are CsvError, carrying the line number (0: no line).
\*---------------------------------------------------------------------------*/
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace io
{

//- A CSV input error at a line of the file
class CsvError : public std::runtime_error
{
public:
    CsvError(std::size_t line, const std::string& msg)
    :
        std::runtime_error(msg), line_(line)
    {}

    //- 1-based line number; 0 if the error has no line
    std::size_t line() const { return line_; }

private:
    std::size_t line_;
};

//- A parsed CSV file: cell texts, trimmed
struct CsvTable
{
    std::vector<std::string> header;
    std::size_t headerLine = 0;
    std::vector<std::vector<std::string>> rows;
    std::vector<std::size_t> rowLines;  //!< 1-based line number of each row

    //- Index of a header column, or nullopt
    std::optional<std::size_t> column(const std::string& name) const
    {
        for (std::size_t i = 0; i < header.size(); ++i)
        {
            if (header[i] == name)
            {
                return i;
            }
        }
        return std::nullopt;
    }
};

//- Relaxations of the default rules (the defaults are the strict ones)
struct CsvOptions
{
    //- Lines whose first non-blank character is this are skipped, like
    //  blank ones ('\0': none)
    char comment = '\0';
    //- When not empty and the first cell of the first line is a number,
    //  the file has no header and its columns are the first names of
    //  this list
    std::vector<std::string> implicitHeader;
};

//- A cell as a finite double, or nullopt (empty, trailing text, nan, inf)
inline std::optional<double> parseNumber(const std::string& cell);

namespace detail
{

inline std::string trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos)
    {
        return "";
    }
    const auto e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
}

inline std::vector<std::string> splitLine(const std::string& line, std::size_t lineNo)
{
    if (line.find('"') != std::string::npos)
    {
        throw CsvError(lineNo, "quoted cells are not supported (found '\"')");
    }
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true)
    {
        const auto comma = line.find(',', start);
        cells.push_back(trim(line.substr(start, comma - start)));
        if (comma == std::string::npos)
        {
            break;
        }
        start = comma + 1;
    }
    return cells;
}

inline void checkHeader(const std::vector<std::string>& cells, std::size_t lineNo)
{
    for (std::size_t i = 0; i < cells.size(); ++i)
    {
        if (cells[i].empty())
        {
            throw CsvError
            (
                lineNo, "header: column " + std::to_string(i + 1) + " has no name"
            );
        }
        for (std::size_t j = 0; j < i; ++j)
        {
            if (cells[j] == cells[i])
            {
                throw CsvError(lineNo, "header: duplicate column '" + cells[i] + "'");
            }
        }
    }
}

//- The implicit header of a first line of data (CsvOptions)
inline std::vector<std::string> implicitHeader
(
    const std::vector<std::string>& cells, const CsvOptions& opt, std::size_t lineNo
)
{
    if (cells.size() > opt.implicitHeader.size())
    {
        throw CsvError
        (
            lineNo,
            std::to_string(cells.size()) + " cells, but a file without a header "
            "has at most " + std::to_string(opt.implicitHeader.size())
          + " columns"
        );
    }
    return {opt.implicitHeader.begin(), opt.implicitHeader.begin() + cells.size()};
}

} // namespace detail

//- Parses the whole text of a CSV file (see file header for the rules)
inline CsvTable parseCsv(const std::string& text, const CsvOptions& opt)
{
    CsvTable t;
    std::size_t pos = 0;
    std::size_t lineNo = 0;
    // Skip a UTF-8 byte order mark
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)
    {
        pos = 3;
    }
    bool haveHeader = false;
    while (pos < text.size())
    {
        auto eol = text.find('\n', pos);
        if (eol == std::string::npos)
        {
            eol = text.size();
        }
        std::string line = text.substr(pos, eol - pos);
        pos = eol + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r')
        {
            line.pop_back();
        }
        const std::string trimmed = detail::trim(line);
        if (trimmed.empty() || (opt.comment != '\0' && trimmed[0] == opt.comment))
        {
            continue;
        }
        std::vector<std::string> cells = detail::splitLine(line, lineNo);
        if (!haveHeader)
        {
            haveHeader = true;
            if (opt.implicitHeader.empty() || !parseNumber(cells[0]))
            {
                detail::checkHeader(cells, lineNo);
                t.header = std::move(cells);
                t.headerLine = lineNo;
                continue;
            }
            t.header = detail::implicitHeader(cells, opt, lineNo);
        }
        if (cells.size() != t.header.size())
        {
            throw CsvError
            (
                lineNo,
                std::to_string(cells.size()) + " cells, but the header has "
              + std::to_string(t.header.size()) + " columns"
            );
        }
        t.rows.push_back(std::move(cells));
        t.rowLines.push_back(lineNo);
    }
    if (!haveHeader)
    {
        throw CsvError(lineNo == 0 ? 1 : lineNo, "empty file: no header line");
    }
    return t;
}

//- Parses with the strict default rules
inline CsvTable parseCsv(const std::string& text)
{
    return parseCsv(text, CsvOptions{});
}

//- Reads and parses the file at path.  Refuses a path that is missing, not
//  a regular file (a directory) or empty; every CsvError names the file:
//  "path: ..." or "path:line: ..."
inline CsvTable readCsvFile(const std::string& path, const CsvOptions& opt = {})
{
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (!fs::exists(st))
    {
        throw CsvError(0, path + ": no such file");
    }
    if (!fs::is_regular_file(st))
    {
        throw CsvError(0, path + ": not a regular file");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        throw CsvError(0, path + ": cannot open for reading");
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str().empty())
    {
        throw CsvError(0, path + ": empty file");
    }
    try
    {
        return parseCsv(text.str(), opt);
    }
    catch (const CsvError& e)
    {
        throw CsvError(e.line(), path + ":" + std::to_string(e.line()) + ": " + e.what());
    }
}

//- A cell as a finite double, or nullopt (empty, trailing text, nan, inf)
inline std::optional<double> parseNumber(const std::string& cell)
{
    const char* b = cell.data();
    const char* e = cell.data() + cell.size();
    if (b != e && *b == '+')
    {
        ++b;    // from_chars rejects an explicit '+'
        if (b != e && (*b == '+' || *b == '-'))
        {
            return std::nullopt;
        }
    }
    if (b == e)
    {
        return std::nullopt;
    }
    double v = 0;
    const auto r = std::from_chars(b, e, v, std::chars_format::general);
    if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
    {
        return std::nullopt;
    }
    return v;
}

//- Cell (row k, column c) of t as a finite double; CsvError naming the
//  line, the column and the cell text otherwise
inline double cellNumber(const CsvTable& t, std::size_t k, std::size_t c)
{
    const auto v = parseNumber(t.rows[k][c]);
    if (!v)
    {
        throw CsvError
        (
            t.rowLines[k],
            "column '" + t.header[c] + "': '" + t.rows[k][c]
          + "' is not a finite number"
        );
    }
    return *v;
}

} // namespace io

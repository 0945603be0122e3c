#include "io/StateFile.hpp"

#include "atomicOutput.hpp"
#include "csvReader.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <system_error>

namespace dem
{

namespace
{

//- Shortest text that reads back as the same double
std::string num(double v)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof(buf), v);
    return std::string(buf, r.ptr);
}

//- One CSV file: header, then one row per index, written atomically
void writeTable
(
    const std::string& path,
    const std::string& header,
    std::size_t rows,
    const std::function<void(std::size_t, std::string&)>& row
)
{
    io::AtomicOutput out(path);
    std::string text = header + '\n';
    std::string line;
    for (std::size_t k = 0; k < rows; ++k)
    {
        line.clear();
        row(k, line);
        text += line;
        text += '\n';
    }
    out.write(text);
    out.commit();
}

void cells(std::string& line, std::initializer_list<double> v)
{
    bool first = true;
    for (const double x : v)
    {
        if (!first) line += ',';
        line += num(x);
        first = false;
    }
}

} // namespace


void writeState
(
    const std::string& dir,
    const SimulationState& s,
    const std::vector<std::pair<std::string, double>>& extras
)
{
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
    {
        throw InputError("cannot create state folder " + dir + ": " + ec.message());
    }
    // An older state.csv first goes: the folder is a state only once the
    // new one is complete
    std::filesystem::remove(dir + "/" + stateMarkerFile(), ec);

    writeTable
    (
        dir + "/particles.csv",
        "x,y,vx,vy,r,theta,omega,fx,fy,torque,fExt_x,fExt_y,torqueExt,"
        "xBuild,yBuild,rBuild",
        s.x.size(),
        [&](std::size_t i, std::string& l)
        {
            cells(l, {s.x[i].x(), s.x[i].y(), s.v[i].x(), s.v[i].y(),
                s.radius[i], s.theta[i], s.omega[i], s.f[i].x(), s.f[i].y(),
                s.torque[i], s.fExt[i].x(), s.fExt[i].y(), s.torqueExt[i],
                s.xBuild[i].x(), s.xBuild[i].y(), s.rBuild[i]});
        }
    );
    writeTable
    (
        dir + "/pairs.csv",
        "i,j,tangential,rolling,fx,fy,torque_i,torque_j,energy",
        s.pairs.size(),
        [&](std::size_t k, std::string& l)
        {
            const auto& p = s.pairs[k];
            l += std::to_string(p.i) + ',' + std::to_string(p.j) + ',';
            cells(l, {p.history.tangential, p.history.rolling, p.force.x(),
                p.force.y(), p.torqueI, p.torqueJ, p.energy});
        }
    );
    writeTable
    (
        dir + "/wallContacts.csv",
        "particle,wall,tangential,rolling,fx,fy,energy,overlap",
        s.wallContacts.size(),
        [&](std::size_t k, std::string& l)
        {
            const auto& r = s.wallContacts[k];
            l += std::to_string(r.particle) + ',' + std::to_string(r.wall) + ',';
            cells(l, {r.history.tangential, r.history.rolling, r.force.x(),
                r.force.y(), r.energy, r.overlap});
        }
    );
    writeTable
    (
        dir + "/walls.csv", "a_x,a_y,b_x,b_y", s.wallA.size(),
        [&](std::size_t w, std::string& l)
        {
            cells(l, {s.wallA[w].x(), s.wallA[w].y(), s.wallB[w].x(),
                s.wallB[w].y()});
        }
    );

    std::vector<std::pair<std::string, double>> entries
    {
        {"time", s.time},
        {"steps", double(s.steps)},
        {"dispBound", s.dispBound},
        {"builds", double(s.builds)},
        {"particles", double(s.x.size())},
        {"pairs", double(s.pairs.size())},
        {"wallContacts", double(s.wallContacts.size())},
        {"walls", double(s.wallA.size())},
    };
    entries.insert(entries.end(), extras.begin(), extras.end());
    writeTable
    (
        dir + "/" + stateMarkerFile(), "name,value", entries.size(),
        [&](std::size_t k, std::string& l)
        {
            l += entries[k].first + ',' + num(entries[k].second);
        }
    );
}


namespace
{

//- A table of the state folder with the named columns, in that order
struct Table
{
    std::string path;
    io::CsvTable t;
    std::vector<std::size_t> col;

    Table(const std::string& file, const std::vector<std::string>& names)
    :
        path(file)
    {
        try
        {
            t = io::readCsvFile(path);
        }
        catch (const io::CsvError& e)
        {
            throw InputError(std::string("state file ") + e.what());
        }
        for (const std::string& n : names)
        {
            const auto c = t.column(n);
            if (!c)
            {
                throw InputError("state file " + path + ": no column '" + n + "'");
            }
            col.push_back(*c);
        }
    }

    std::size_t rows() const { return t.rows.size(); }

    double at(std::size_t k, std::size_t c) const
    {
        try
        {
            return io::cellNumber(t, k, col[c]);
        }
        catch (const io::CsvError& e)
        {
            throw InputError
            (
                "state file " + path + ":" + std::to_string(e.line()) + ": "
              + e.what()
            );
        }
    }

    //- A non-negative whole number that fits an int
    int index(std::size_t k, std::size_t c) const
    {
        const double v = at(k, c);
        if (!(v >= 0 && v < 2147483647.0 && v == std::floor(v)))
        {
            throw InputError
            (
                "state file " + path + ":" + std::to_string(t.rowLines[k])
              + ": column '" + t.header[col[c]] + "': "
              + t.rows[k][col[c]] + " is not an index"
            );
        }
        return static_cast<int>(v);
    }

    Vec2 vec(std::size_t k, std::size_t c) const
    {
        return Vec2(at(k, c), at(k, c + 1));
    }

    void requireRows(double n) const
    {
        if (double(rows()) != n)
        {
            throw InputError
            (
                "state file " + path + ": " + std::to_string(rows())
              + " rows, state.csv says " + num(n) + " (an interrupted write?)"
            );
        }
    }
};

std::map<std::string, double> readEntries(const std::string& dir)
{
    const Table e(dir + "/" + stateMarkerFile(), {"name", "value"});
    std::map<std::string, double> m;
    for (std::size_t k = 0; k < e.rows(); ++k)
    {
        m[e.t.rows[k][e.col[0]]] = e.at(k, 1);
    }
    for (const char* key :
        {"time", "steps", "dispBound", "builds", "particles", "pairs",
         "wallContacts", "walls"})
    {
        if (!m.count(key))
        {
            throw InputError("state file " + e.path + ": no entry '" + key + "'");
        }
    }
    return m;
}

void readParticles(const std::string& dir, double n, SimulationState& s)
{
    const Table p
    (
        dir + "/particles.csv",
        {"x", "y", "vx", "vy", "r", "theta", "omega", "fx", "fy", "torque",
         "fExt_x", "fExt_y", "torqueExt", "xBuild", "yBuild", "rBuild"}
    );
    p.requireRows(n);
    for (std::size_t i = 0; i < p.rows(); ++i)
    {
        s.x.push_back(p.vec(i, 0));
        s.v.push_back(p.vec(i, 2));
        const double r = p.at(i, 4);
        if (!(r > 0))
        {
            throw InputError
            (
                "state file " + p.path + ":" + std::to_string(p.t.rowLines[i])
              + ": column 'r': " + num(r) + " is not a radius (> 0)"
            );
        }
        s.radius.push_back(r);
        s.theta.push_back(p.at(i, 5));
        s.omega.push_back(p.at(i, 6));
        s.f.push_back(p.vec(i, 7));
        s.torque.push_back(p.at(i, 9));
        s.fExt.push_back(p.vec(i, 10));
        s.torqueExt.push_back(p.at(i, 12));
        s.xBuild.push_back(p.vec(i, 13));
        s.rBuild.push_back(p.at(i, 15));
    }
}

void readContacts
(
    const std::string& dir,
    const std::map<std::string, double>& m,
    SimulationState& s
)
{
    const Table q
    (
        dir + "/pairs.csv",
        {"i", "j", "tangential", "rolling", "fx", "fy", "torque_i",
         "torque_j", "energy"}
    );
    q.requireRows(m.at("pairs"));
    for (std::size_t k = 0; k < q.rows(); ++k)
    {
        s.pairs.push_back
        ({
            q.index(k, 0), q.index(k, 1), {q.at(k, 2), q.at(k, 3)},
            q.vec(k, 4), q.at(k, 6), q.at(k, 7), q.at(k, 8)
        });
    }
    const Table w
    (
        dir + "/wallContacts.csv",
        {"particle", "wall", "tangential", "rolling", "fx", "fy", "energy",
         "overlap"}
    );
    w.requireRows(m.at("wallContacts"));
    for (std::size_t k = 0; k < w.rows(); ++k)
    {
        s.wallContacts.push_back
        ({
            w.index(k, 0), w.index(k, 1), {w.at(k, 2), w.at(k, 3)},
            w.vec(k, 4), w.at(k, 6), w.at(k, 7)
        });
    }
    const Table g(dir + "/walls.csv", {"a_x", "a_y", "b_x", "b_y"});
    g.requireRows(m.at("walls"));
    for (std::size_t k = 0; k < g.rows(); ++k)
    {
        s.wallA.push_back(g.vec(k, 0));
        s.wallB.push_back(g.vec(k, 2));
    }
}

} // namespace


SimulationState readState
(
    const std::string& dir,
    std::map<std::string, double>* extras
)
{
    const std::map<std::string, double> m = readEntries(dir);
    // counts are whole numbers a double holds exactly (below 2^53)
    auto count = [&](const char* key)
    {
        const double v = m.at(key);
        if (!(v >= 0 && v <= 9007199254740992.0 && v == std::floor(v)))
        {
            throw InputError
            (
                "state file " + dir + "/" + stateMarkerFile() + ": " + key
              + " " + num(v) + " is not a count"
            );
        }
        return static_cast<long>(v);
    };
    SimulationState s;
    s.time = m.at("time");
    s.steps = count("steps");
    s.dispBound = m.at("dispBound");
    s.builds = count("builds");
    readParticles(dir, m.at("particles"), s);
    readContacts(dir, m, s);
    if (extras) *extras = m;
    return s;
}

} // namespace dem

// Case file and particle CSV reading and validation (CaseConfig.hpp)
#include "io/CaseConfig.hpp"

#include "particles/RandomPacking.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace lbm
{

using nlohmann::json;

namespace
{

enum class Type { number, integer, string, boolean, object };

struct KeySpec
{
    const char* name;
    Type type;
    bool required;
    //- Allowed range, open (exclusive) or closed at each end
    double lo = -std::numeric_limits<double>::infinity();
    bool loOpen = false;
    double hi = std::numeric_limits<double>::infinity();
    bool hiOpen = false;
    std::vector<std::string> choices = {};
};

constexpr double inf = std::numeric_limits<double>::infinity();

const std::map<std::string, std::vector<KeySpec>>& schema()
{
    static const std::map<std::string, std::vector<KeySpec>> s{
        {"domain", {
            {"lengthX", Type::number, true, 0, true},
            {"lengthY", Type::number, true, 0, true},
            {"spacing", Type::number, true, 0, true},
            {"boundaryX", Type::string, false, -inf, false, inf, false,
             {"pressure", "periodic"}},
            {"boundaryY", Type::string, false, -inf, false, inf, false,
             {"periodic", "wall"}},
        }},
        {"fluid", {
            {"density", Type::number, true, 0, true},
            {"kinematicViscosity", Type::number, true, 0, true},
        }},
        {"flow", {
            {"pressureDrop", Type::number, false, 0, false},
            {"hydraulicGradient", Type::number, false, 0, false},
            {"gravity", Type::number, false, 0, true},
            {"bodyForceOn", Type::string, false, -inf, false, inf, false,
             {"mixture", "fluid"}},
        }},
        {"particles", {
            {"file", Type::string, false},
            {"random", Type::object, false},
            {"hydrodynamicFactor", Type::number, false, 0, true, 1, false},
            {"allowOverlap", Type::boolean, false},
        }},
        {"particles.random", {
            {"count", Type::integer, false, 0, false},
            {"porosity", Type::number, false, 0, true, 1, true},
            {"diameter", Type::number, true, 0, true},
            {"seed", Type::integer, false, 0, false},
            {"minGap", Type::number, false, 0, false},
        }},
        {"lattice", {
            {"collision", Type::string, false, -inf, false, inf, false,
             {"BGK", "TRT"}},
            {"magicParameter", Type::number, false, 0, true},
            {"kernel", Type::string, false, -inf, false, inf, false,
             {"AA", "pull"}},
            {"tau", Type::number, false, 0.5, true},
            {"tauMax", Type::number, false, 0.5, true},
            {"maxDensityVariation", Type::number, false, 0, true, 0.1, false},
            {"maxMach", Type::number, false, 0, true, 0.3, false},
            {"velocityEstimate", Type::number, false, 0, false},
        }},
        {"run", {
            {"maxSteps", Type::integer, true, 1, false},
            {"checkInterval", Type::integer, false, 1, false},
            {"steadyWindow", Type::integer, false, 2, false},
            {"steadyTolerance", Type::number, false, 0, true},
            {"progressInterval", Type::integer, false, 0, false},
            {"checkpointInterval", Type::integer, false, 0, false},
            {"restartFrom", Type::string, false},
        }},
        {"output", {
            {"directory", Type::string, false},
            {"hdf5", Type::boolean, false},
            {"fieldsInterval", Type::integer, false, 0, false},
        }},
    };
    return s;
}

const std::vector<std::string> requiredSections{"domain", "fluid", "flow",
                                                "run"};

std::string closest(const std::string& key,
                    const std::vector<std::string>& valid)
{
    std::string best;
    std::size_t bestD = std::numeric_limits<std::size_t>::max();
    for (const std::string& v : valid)
    {
        const std::size_t d = editDistance(key, v);
        if (d < bestD)
        {
            bestD = d;
            best = v;
        }
    }
    return best;
}

std::string listOf(const std::vector<std::string>& v)
{
    std::string s;
    for (const std::string& x : v)
    {
        s += (s.empty() ? "" : ", ") + x;
    }
    return s;
}

std::string rangeText(const KeySpec& k)
{
    std::ostringstream os;
    os << (k.loOpen ? "(" : "[") << k.lo << ", " << k.hi
       << (k.hiOpen ? ")" : "]");
    return os.str();
}

//- Check one section; returns the validated object (possibly empty)
void checkSection(const std::string& name, const json& obj,
                  std::vector<std::string>& errors)
{
    const auto& specs = schema().at(name);
    std::vector<std::string> valid;
    for (const KeySpec& k : specs) { valid.push_back(k.name); }
    for (auto it = obj.begin(); it != obj.end(); ++it)
    {
        if (std::find(valid.begin(), valid.end(), it.key()) == valid.end())
        {
            errors.push_back
            (
                "unknown key '" + name + "." + it.key() + "'; did you mean '"
              + closest(it.key(), valid) + "'? (valid: " + listOf(valid)
              + ")"
            );
        }
    }
    for (const KeySpec& k : specs)
    {
        const std::string path = name + "." + k.name;
        if (!obj.contains(k.name))
        {
            if (k.required)
            {
                errors.push_back("missing required key '" + path + "'");
            }
            continue;
        }
        const json& v = obj.at(k.name);
        switch (k.type)
        {
            case Type::string:
            {
                if (!v.is_string())
                {
                    errors.push_back("'" + path + "' must be a string");
                    break;
                }
                const std::string s = v.get<std::string>();
                if
                (
                    !k.choices.empty()
                 && std::find(k.choices.begin(), k.choices.end(), s)
                     == k.choices.end()
                )
                {
                    errors.push_back
                    (
                        "'" + path + "' = '" + s + "' is not valid; did you "
                        "mean '" + closest(s, k.choices) + "'? (valid: "
                      + listOf(k.choices) + ")"
                    );
                }
                break;
            }
            case Type::object:
                if (!v.is_object())
                {
                    errors.push_back("'" + path + "' must be an object");
                }
                else
                {
                    checkSection(path, v, errors);
                }
                break;
            case Type::boolean:
                if (!v.is_boolean())
                {
                    errors.push_back("'" + path + "' must be true or false");
                }
                break;
            case Type::number:
            case Type::integer:
            {
                if (!v.is_number())
                {
                    errors.push_back("'" + path + "' must be a number");
                    break;
                }
                const double x = v.get<double>();
                if (k.type == Type::integer && x != std::floor(x))
                {
                    errors.push_back("'" + path + "' must be an integer");
                    break;
                }
                const bool lowOk = k.loOpen ? x > k.lo : x >= k.lo;
                const bool highOk = k.hiOpen ? x < k.hi : x <= k.hi;
                if (!std::isfinite(x) || !lowOk || !highOk)
                {
                    std::ostringstream os;
                    os << "'" << path << "' = " << x << " is outside "
                       << rangeText(k);
                    errors.push_back(os.str());
                }
                break;
            }
        }
    }
}

template<class T>
void get(const json& j, const char* sec, const char* key, T& out)
{
    if (j.contains(sec) && j.at(sec).is_object() && j.at(sec).contains(key))
    {
        out = j.at(sec).at(key).get<T>();
    }
}

std::string joinPath(const std::string& dir, const std::string& file)
{
    if (file.empty() || file[0] == '/' || dir.empty() || dir == ".")
    {
        return file;
    }
    return dir + "/" + file;
}

} // namespace


std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) { row[j] = j; }
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t up = row[j];
            const bool same = std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
            row[j] = std::min({row[j] + 1, row[j - 1] + 1,
                               diag + (same ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}


int CaseConfig::nx() const
{
    return static_cast<int>(std::lround(lengthX / spacing));
}


int CaseConfig::ny() const
{
    return static_cast<int>(std::lround(lengthY / spacing));
}


std::vector<ParticleInput> readParticleCsv(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
    {
        throw CaseError("cannot open particle file '" + path + "'");
    }
    std::vector<ParticleInput> out;
    std::vector<std::string> cols{"x", "y", "d", "u", "v", "omega"};
    std::vector<int> order{0, 1, 2, 3, 4, 5};
    std::string line;
    int lineNo = 0;
    bool first = true;
    std::vector<std::string> errors;
    while (std::getline(in, line))
    {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') { line.pop_back(); }
        const auto nb = line.find_first_not_of(" \t");
        if (nb == std::string::npos || line[nb] == '#') { continue; }
        std::vector<std::string> fields;
        std::stringstream ss(line);
        std::string f;
        while (std::getline(ss, f, ','))
        {
            const auto a = f.find_first_not_of(" \t");
            const auto b = f.find_last_not_of(" \t");
            fields.push_back
            (
                a == std::string::npos ? "" : f.substr(a, b - a + 1)
            );
        }
        if (first)
        {
            first = false;
            char* end = nullptr;
            std::strtod(fields[0].c_str(), &end);
            if (end == fields[0].c_str())
            {
                // Header: columns by name
                order.clear();
                for (const std::string& h : fields)
                {
                    const auto it = std::find(cols.begin(), cols.end(), h);
                    if (it == cols.end())
                    {
                        throw CaseError
                        (
                            path + ":" + std::to_string(lineNo)
                          + ": unknown column '" + h + "'; did you mean '"
                          + closest(h, cols) + "'? (valid: " + listOf(cols)
                          + ")"
                        );
                    }
                    order.push_back(static_cast<int>(it - cols.begin()));
                }
                for (int need = 0; need < 3; ++need)
                {
                    if (std::find(order.begin(), order.end(), need)
                        == order.end())
                    {
                        throw CaseError
                        (
                            path + ": missing column '" + cols[need] + "'"
                        );
                    }
                }
                continue;
            }
        }
        if (fields.size() < 3 || fields.size() > order.size())
        {
            errors.push_back
            (
                path + ":" + std::to_string(lineNo) + ": expected 3 to "
              + std::to_string(order.size()) + " values, got "
              + std::to_string(fields.size())
            );
            continue;
        }
        double v[6] = {0, 0, 0, 0, 0, 0};
        bool ok = true;
        for (std::size_t k = 0; k < fields.size(); ++k)
        {
            char* end = nullptr;
            const double x = std::strtod(fields[k].c_str(), &end);
            if (fields[k].empty() || *end != '\0' || !std::isfinite(x))
            {
                errors.push_back
                (
                    path + ":" + std::to_string(lineNo) + ": '" + fields[k]
                  + "' is not a number"
                );
                ok = false;
                break;
            }
            v[order[k]] = x;
        }
        if (!ok) { continue; }
        if (!(v[2] > 0.0))
        {
            errors.push_back
            (
                path + ":" + std::to_string(lineNo) + ": diameter must be > 0"
            );
            continue;
        }
        out.push_back({v[0], v[1], v[2], v[3], v[4], v[5]});
    }
    if (!errors.empty())
    {
        std::string m;
        for (const std::string& e : errors) { m += e + "\n"; }
        throw CaseError(m);
    }
    return out;
}


void checkParticles(const CaseConfig& c, std::vector<std::string>& errors,
                    std::vector<std::string>& warnings)
{
    const bool perX = c.boundaryX == "periodic";
    const bool perY = c.boundaryY == "periodic";
    const double h = c.spacing;
    std::size_t overlaps = 0;
    std::string firstOverlaps;
    double dMin = inf;
    for (std::size_t p = 0; p < c.particles.size(); ++p)
    {
        const ParticleInput& q = c.particles[p];
        const double rh = 0.5 * c.hydrodynamicFactor * q.d;
        dMin = std::min(dMin, 2.0 * rh);
        std::ostringstream id;
        id << "particle " << p + 1 << " at (" << q.x << ", " << q.y << ")";
        // Open x edges: keep two node columns of pure fluid for Zou-He
        const double mx = perX
            ? 0.0
            : rh + (c.boundaryX == "pressure" ? 2 * h : 0);
        const double my = perY ? 0.0 : rh;
        if
        (
            q.x < mx || q.x > c.lengthX - mx || q.y < my
         || q.y > c.lengthY - my
         || (perX && (q.x < 0 || q.x >= c.lengthX))
         || (perY && (q.y < 0 || q.y >= c.lengthY))
        )
        {
            errors.push_back
            (
                id.str() + " is outside the domain"
              + std::string(perX ? "" : " (or its hydrodynamic disk reaches"
                " within 2 cells of the inlet/outlet)")
            );
        }
        // A disk must not overlap its own periodic image
        const double period = std::min(perX ? c.lengthX : inf,
                                       perY ? c.lengthY : inf);
        if (2.0 * rh >= period)
        {
            errors.push_back
            (
                id.str() + " is not narrower than the period ("
              + std::to_string(2.0 * rh) + " >= "
              + std::to_string(period) + " m)"
            );
        }
        for (std::size_t o = p + 1; o < c.particles.size(); ++o)
        {
            const ParticleInput& r = c.particles[o];
            double dx = q.x - r.x;
            double dy = q.y - r.y;
            if (perX) { dx -= c.lengthX * std::round(dx / c.lengthX); }
            if (perY) { dy -= c.lengthY * std::round(dy / c.lengthY); }
            const double s = rh + 0.5 * c.hydrodynamicFactor * r.d;
            if (dx * dx + dy * dy < s * s * (1.0 - 1e-12))
            {
                if (++overlaps <= 5)
                {
                    firstOverlaps += " " + std::to_string(p + 1) + "-"
                        + std::to_string(o + 1);
                }
            }
        }
    }
    if (overlaps > 0)
    {
        const std::string m = std::to_string(overlaps)
            + " pairs of overlapping hydrodynamic disks (first:"
            + firstOverlaps + ")";
        if (c.allowOverlap)
        {
            warnings.push_back(m + "; shared cells follow SolidFraction.hpp");
        }
        else
        {
            errors.push_back(m + "; set particles.allowOverlap to accept");
        }
    }
    if (!c.particles.empty() && dMin / h < 8.0)
    {
        warnings.push_back
        (
            "smallest hydrodynamic diameter is " + std::to_string(dMin / h)
          + " cells; the IMB force error grows below ~10 cells"
        );
    }
}


CaseConfig parseCase(const std::string& jsonText,
                     const std::string& caseDirectory)
{
    json j;
    try
    {
        j = json::parse(jsonText, nullptr, true, true);
    }
    catch (const json::parse_error& e)
    {
        throw CaseError
        (
            std::string("case file is not valid JSON: ") + e.what()
        );
    }
    if (!j.is_object())
    {
        throw CaseError("case file must be a JSON object");
    }
    std::vector<std::string> errors;
    std::vector<std::string> sections;
    for (const auto& kv : schema())
    {
        if (kv.first.find('.') == std::string::npos)
        {
            sections.push_back(kv.first);
        }
    }
    for (auto it = j.begin(); it != j.end(); ++it)
    {
        if (std::find(sections.begin(), sections.end(), it.key())
            == sections.end())
        {
            errors.push_back
            (
                "unknown section '" + it.key() + "'; did you mean '"
              + closest(it.key(), sections) + "'? (valid: " + listOf(sections)
              + ")"
            );
        }
        else if (!it.value().is_object())
        {
            errors.push_back("section '" + it.key() + "' must be an object");
        }
        else
        {
            checkSection(it.key(), it.value(), errors);
        }
    }
    for (const std::string& s : requiredSections)
    {
        if (!j.contains(s))
        {
            errors.push_back("missing required section '" + s + "'");
        }
    }
    if (!errors.empty())
    {
        std::string m;
        for (const std::string& e : errors) { m += e + "\n"; }
        throw CaseError(m);
    }

    CaseConfig c;
    c.caseDirectory = caseDirectory;
    get(j, "domain", "lengthX", c.lengthX);
    get(j, "domain", "lengthY", c.lengthY);
    get(j, "domain", "spacing", c.spacing);
    get(j, "domain", "boundaryX", c.boundaryX);
    get(j, "domain", "boundaryY", c.boundaryY);
    get(j, "fluid", "density", c.density);
    get(j, "fluid", "kinematicViscosity", c.kinematicViscosity);
    const json& flow = j.at("flow");
    const bool hasDp = flow.contains("pressureDrop");
    const bool hasI = flow.contains("hydraulicGradient");
    if (hasDp == hasI)
    {
        errors.push_back
        (
            "flow: give exactly one of 'pressureDrop' [Pa] or "
            "'hydraulicGradient' [-]"
        );
    }
    else if (hasDp)
    {
        c.pressureDrop = flow.at("pressureDrop").get<double>();
    }
    else
    {
        double g = 9.81;
        get(j, "flow", "gravity", g);
        c.pressureDrop = c.density * g
            * flow.at("hydraulicGradient").get<double>()
            * c.lengthX;
    }
    get(j, "flow", "bodyForceOn", c.bodyForceOn);
    if (flow.contains("bodyForceOn") && c.boundaryX != "periodic")
    {
        errors.push_back
        (
            "flow.bodyForceOn only applies with domain.boundaryX periodic"
        );
    }
    if (flow.contains("gravity") && hasDp)
    {
        errors.push_back("flow.gravity is only used with hydraulicGradient");
    }
    get(j, "particles", "file", c.particleFile);
    get(j, "particles", "hydrodynamicFactor", c.hydrodynamicFactor);
    get(j, "particles", "allowOverlap", c.allowOverlap);
    get(j, "lattice", "collision", c.collision);
    get(j, "lattice", "magicParameter", c.magicParameter);
    get(j, "lattice", "kernel", c.kernel);
    if (j.contains("lattice") && j.at("lattice").contains("tau"))
    {
        c.tau = j.at("lattice").at("tau").get<double>();
    }
    get(j, "lattice", "tauMax", c.tauMax);
    get(j, "lattice", "maxDensityVariation", c.maxDensityVariation);
    get(j, "lattice", "maxMach", c.maxMach);
    get(j, "lattice", "velocityEstimate", c.velocityEstimate);
    get(j, "run", "maxSteps", c.maxSteps);
    get(j, "run", "checkInterval", c.checkInterval);
    get(j, "run", "steadyWindow", c.steadyWindow);
    get(j, "run", "steadyTolerance", c.steadyTolerance);
    get(j, "run", "progressInterval", c.progressInterval);
    get(j, "run", "checkpointInterval", c.checkpointInterval);
    get(j, "run", "restartFrom", c.restartFrom);
    if (!c.restartFrom.empty())
    {
        c.restartFrom = joinPath(caseDirectory, c.restartFrom);
        if (!std::ifstream(c.restartFrom))
        {
            errors.push_back
            (
                "run.restartFrom: cannot open '" + c.restartFrom + "'"
            );
        }
    }
    get(j, "output", "directory", c.outputDirectory);
    get(j, "output", "hdf5", c.hdf5);
    get(j, "output", "fieldsInterval", c.fieldsInterval);

    // Lattice fits the domain
    for (const auto& [name, L] :
         {std::pair<const char*, double>{"lengthX", c.lengthX},
          {"lengthY", c.lengthY}})
    {
        const double n = L / c.spacing;
        if (std::abs(n - std::round(n)) > 1e-6 * n || std::round(n) < 3)
        {
            std::ostringstream os;
            os << "domain." << name << " / spacing = " << n
               << " must be a whole number of cells >= 3";
            errors.push_back(os.str());
        }
    }
    if (j.contains("particles"))
    {
        const json& pj = j.at("particles");
        if (pj.contains("file") == pj.contains("random"))
        {
            errors.push_back
            (
                "particles: give exactly one of 'file' (CSV) or 'random'"
            );
        }
        else if (pj.contains("random"))
        {
            const json& r = pj.at("random");
            if (r.contains("count") == r.contains("porosity"))
            {
                errors.push_back
                (
                    "particles.random: give exactly one of 'count' or "
                    "'porosity'"
                );
            }
            else if (errors.empty())
            {
                RandomPackingInput ri;
                ri.lengthX = c.lengthX;
                ri.lengthY = c.lengthY;
                ri.diameter = r.at("diameter").get<double>();
                ri.periodicX = c.boundaryX == "periodic";
                ri.periodicY = c.boundaryY == "periodic";
                ri.margin = c.boundaryX == "pressure" ? 2.0 * c.spacing : 0.0;
                ri.seed = r.value("seed", 1ul);
                ri.minGap = r.value("minGap", 0.0);
                if (r.contains("count"))
                {
                    ri.count = r.at("count").get<long>();
                }
                else
                {
                    // Porosity with the hydrodynamic diameter (seed
                    // convention, validation/seedTable1/README.md)
                    const double dh = c.hydrodynamicFactor * ri.diameter;
                    ri.count = std::lround
                    (
                        (1.0 - r.at("porosity").get<double>()) * c.lengthX
                      * c.lengthY / (M_PI * dh * dh / 4.0)
                    );
                }
                try
                {
                    c.particles = randomPacking(ri);
                }
                catch (const CaseError& e)
                {
                    errors.push_back(e.what());
                }
            }
        }
    }
    if (!c.particleFile.empty() && errors.empty())
    {
        try
        {
            c.particles =
                readParticleCsv(joinPath(caseDirectory, c.particleFile));
        }
        catch (const CaseError& e)
        {
            errors.push_back(e.what());
        }
    }
    if (errors.empty())
    {
        checkParticles(c, errors, c.warnings);
    }
    if (!errors.empty())
    {
        std::string m;
        for (const std::string& e : errors) { m += e + "\n"; }
        throw CaseError(m);
    }
    return c;
}


CaseConfig readCase(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
    {
        throw CaseError("cannot open case file '" + path + "'");
    }
    std::stringstream ss;
    ss << in.rdbuf();
    const auto slash = path.find_last_of('/');
    return parseCase
    (
        ss.str(), slash == std::string::npos ? "." : path.substr(0, slash)
    );
}

} // namespace lbm

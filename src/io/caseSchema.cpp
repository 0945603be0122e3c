// Declarative JSON case validation (caseSchema.hpp)
#include "caseSchema.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

namespace io
{

using nlohmann::json;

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
            const bool same =
                std::tolower(static_cast<unsigned char>(a[i - 1]))
             == std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1,
                               diag + (same ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}


std::string closestName
(
    const std::string& name, const std::vector<std::string>& candidates
)
{
    std::string best;
    std::size_t bestD = std::numeric_limits<std::size_t>::max();
    for (const std::string& c : candidates)
    {
        const std::size_t d = editDistance(name, c);
        if (d < bestD)
        {
            bestD = d;
            best = c;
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


void Problems::add(std::string line)
{
    while (!line.empty() && line.back() == '\n')
    {
        line.pop_back();
    }
    lines_.push_back(std::move(line));
}


void Problems::at(const std::string& path, const std::string& text)
{
    if (path.empty())
    {
        add((file_.empty() ? "case: " : "") + text);
    }
    else
    {
        add(path + ": " + text);
    }
}


std::string Problems::message() const
{
    std::string m;
    for (const std::string& l : lines_)
    {
        m += (file_.empty() ? "" : file_ + ": ") + l + "\n";
    }
    return m;
}


Key& Key::of(Schema s)
{
    schema = std::make_shared<const Schema>(std::move(s));
    return *this;
}


std::vector<std::string> Schema::names() const
{
    std::vector<std::string> n;
    for (const Key& k : keys)
    {
        n.push_back(k.name);
    }
    return n;
}


const Key* Schema::find(const std::string& name) const
{
    for (const Key& k : keys)
    {
        if (k.name == name)
        {
            return &k;
        }
    }
    return nullptr;
}


std::string keyPath(const std::string& path, const std::string& key)
{
    return path.empty() ? key : path + "." + key;
}


std::string elementPath(const std::string& path, std::size_t i)
{
    return path + "[" + std::to_string(i) + "]";
}


void unknownName
(
    const std::string& path, const std::string& what,
    const std::string& value, const std::vector<std::string>& valid,
    Problems& p
)
{
    const std::string hint = "did you mean '" + closestName(value, valid)
        + "'? (valid: " + listOf(valid) + ")";
    if (p.wording() == Wording::quoted)
    {
        p.add("'" + path + "' = '" + value + "' is not valid; " + hint);
    }
    else
    {
        p.at(path, "unknown " + what + " '" + value + "'; " + hint);
    }
}


namespace
{

//- Largest integer up to which every integer is a double (2^53)
constexpr double maxExactInteger = 9007199254740992.0;

//- "must be <what>" at path
void wrongType
(
    const std::string& path, const std::string& what, const json& v,
    Problems& p
)
{
    if (p.wording() == Wording::quoted)
    {
        p.add("'" + path + "' must be " + what);
    }
    else
    {
        p.at(path, "must be " + what + ", got " + v.dump());
    }
}


std::string rangeText(const Key& k)
{
    std::ostringstream os;
    os << (k.loOpen ? "(" : "[") << k.lo << ", " << k.hi
       << (k.hiOpen ? ")" : "]");
    return os.str();
}


bool checkNumber
(
    const json& v, const Key& k, const std::string& path, Problems& p
)
{
    if (!v.is_number())
    {
        wrongType(path, "a number", v, p);
        return false;
    }
    const double x = v.get<double>();
    if (k.type == Type::integer && x != std::floor(x))
    {
        wrongType(path, "an integer", v, p);
        return false;
    }
    // The readers take an integer key as a 64-bit integer: 1e300 or
    // 2^64 - 1 would convert out of range (undefined, or negative)
    if (k.type == Type::integer && !(std::fabs(x) <= maxExactInteger))
    {
        wrongType(path, "an integer of magnitude at most 2^53", v, p);
        return false;
    }
    const bool lowOk = k.loOpen ? x > k.lo : x >= k.lo;
    const bool highOk = k.hiOpen ? x < k.hi : x <= k.hi;
    if (std::isfinite(x) && lowOk && highOk)
    {
        return true;
    }
    std::ostringstream os;
    if (p.wording() == Wording::quoted)
    {
        os << "'" << path << "' = " << x << " is outside " << rangeText(k);
        p.add(os.str());
    }
    else
    {
        os << x << " is out of range " << rangeText(k);
        p.at(path, os.str());
    }
    return false;
}


bool checkString
(
    const json& v, const Key& k, const std::string& path, Problems& p
)
{
    if (!v.is_string())
    {
        wrongType(path, "a string", v, p);
        return false;
    }
    const std::string s = v.get<std::string>();
    if
    (
        !k.choices.empty()
     && std::find(k.choices.begin(), k.choices.end(), s) == k.choices.end()
    )
    {
        unknownName(path, "value", s, k.choices, p);
        return false;
    }
    return true;
}


bool checkList
(
    const json& v, const Key& k, const std::string& path, Problems& p
)
{
    if (!v.is_array() || (k.mustBeNonEmpty && v.empty()))
    {
        wrongType(path, k.mustBeNonEmpty ? "a non-empty list" : "a list", v, p);
        return false;
    }
    bool ok = true;
    if (k.schema)
    {
        for (std::size_t i = 0; i < v.size(); ++i)
        {
            ok = check(v[i], *k.schema, elementPath(path, i), p) && ok;
        }
    }
    return ok;
}

} // namespace


bool checkValue
(
    const json& v, const Key& k, const std::string& path, Problems& p
)
{
    switch (k.type)
    {
        case Type::number:
        case Type::integer:
            return checkNumber(v, k, path, p);
        case Type::string:
            return checkString(v, k, path, p);
        case Type::boolean:
            if (!v.is_boolean())
            {
                wrongType(path, "true or false", v, p);
                return false;
            }
            return true;
        case Type::object:
            if (k.schema)
            {
                return check(v, *k.schema, path, p);
            }
            if (!v.is_object())
            {
                wrongType(path, "an object", v, p);
                return false;
            }
            return true;
        case Type::list:
            return checkList(v, k, path, p);
        case Type::pair:
            if (!v.is_array() || v.size() != 2 || !v[0].is_number()
                || !v[1].is_number())
            {
                wrongType(path, "[x, y]", v, p);
                return false;
            }
            return true;
    }
    return true;
}


bool check
(
    const json& j, const Schema& s, const std::string& path, Problems& p
)
{
    if (!j.is_object())
    {
        wrongType
        (
            path,
            p.wording() == Wording::quoted ? "an object" : "an object { ... }",
            j, p
        );
        return false;
    }
    const std::size_t before = p.size();
    const std::vector<std::string> valid = s.names();
    for (auto it = j.begin(); it != j.end(); ++it)
    {
        if (s.find(it.key()))
        {
            continue;
        }
        const std::string hint = "did you mean '"
            + closestName(it.key(), valid) + "'? (valid";
        if (p.wording() == Wording::quoted)
        {
            p.add("unknown " + s.noun + " '" + keyPath(path, it.key()) + "'; "
                + hint + ": " + listOf(valid) + ")");
        }
        else
        {
            p.at(path, "unknown " + s.noun + " '" + it.key() + "'; " + hint
                + " " + s.noun + "s: " + listOf(valid) + ")");
        }
    }
    for (const Key& k : s.keys)
    {
        const std::string kp = keyPath(path, k.name);
        if (j.contains(k.name))
        {
            checkValue(j.at(k.name), k, kp, p);
        }
        else if (k.isRequired && p.wording() == Wording::quoted)
        {
            p.add("missing required " + s.noun + " '" + kp + "'");
        }
        else if (k.isRequired)
        {
            p.at(path, "missing " + s.noun + " '" + k.name + "'");
        }
    }
    return p.size() == before;
}

} // namespace io

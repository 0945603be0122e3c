/*---------------------------------------------------------------------------*\
    caseSchema.hpp -- declarative validation of a JSON case object, shared
    by the lbmImb2D case file (src/lbm/io/CaseConfig) and the DEM case
    (src/dem/io/CaseInput).

Description
    A Schema lists the valid keys of one JSON object: type (number,
    integer, string, bool, object, list, [x, y] pair), required or not,
    range with open or closed ends, allowed choices, and the schema of a
    nested object or of each element of a list.  check() walks the object
    and records EVERY problem in a Problems collector: an unknown key with
    the closest valid name ("did you mean", case-insensitive edit distance)
    and the valid list, a missing required key, a wrong type, a value out
    of range or not among the choices.  Each problem names its key path,
    e.g. contactLaws[0].restitution.  The caller adds its semantic checks
    to the same collector and then throws its own error type with
    Problems::message(), one line per problem, each prefixed with the case
    file when it is known.

    One module for both readers, because the two had grown two copies of
    the same validator and of editDistance.  Two Wordings are kept because
    users, scripts and tests know each reader's messages:
      quoted    'domain.spacing' = -1 is outside (0, inf]   (lbmImb2D)
      prefixed  domain.spacing: -1 is out of range (0, inf]  (DEM)

Usage
    \verbatim
    using namespace io;
    const Schema s{{number("density").required().above(0),
                    text("kernel").oneOf({"AA", "pull"}),
                    list("laws").nonEmpty().of(Schema{{...}})}};
    Problems p(Wording::prefixed, "case.json");
    check(json, s, "", p);
    if (!p.empty()) throw MyError(p.message());
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace io
{

//- Levenshtein distance, case-insensitive (for "did you mean")
std::size_t editDistance(const std::string& a, const std::string& b);

//- The candidate nearest to name by editDistance (first of equals)
std::string closestName
(
    const std::string& name, const std::vector<std::string>& candidates
);

//- "a, b, c"
std::string listOf(const std::vector<std::string>& v);

//- How problems are phrased (see the file header)
enum class Wording { quoted, prefixed };

//- Every problem found in a case, in the order found
class Problems
{
public:
    explicit Problems(Wording w = Wording::quoted, std::string file = "")
    :
        wording_(w), file_(std::move(file))
    {}

    //- A complete line (a trailing newline is dropped)
    void add(std::string line);

    //- "path: text" (prefixed wording; the top level is "case: " when no
    //  file is known)
    void at(const std::string& path, const std::string& text);

    bool empty() const { return lines_.empty(); }
    std::size_t size() const { return lines_.size(); }
    Wording wording() const { return wording_; }
    const std::vector<std::string>& lines() const { return lines_; }

    //- One line per problem, each ending in '\n', prefixed "file: " when
    //  the file is known
    std::string message() const;

private:
    Wording wording_;
    std::string file_;
    std::vector<std::string> lines_;
};

enum class Type { number, integer, string, boolean, object, list, pair };

struct Schema;

//- One valid key of an object; built by the functions below and refined
//  with the chained setters
struct Key
{
    std::string name;
    Type type = Type::number;
    bool isRequired = false;
    double lo = -std::numeric_limits<double>::infinity();
    bool loOpen = false;
    double hi = std::numeric_limits<double>::infinity();
    bool hiOpen = false;
    std::vector<std::string> choices;
    bool mustBeNonEmpty = false;
    //- object: its keys; list: the keys of each element (an object)
    std::shared_ptr<const Schema> schema;

    Key& required() { isRequired = true; return *this; }
    Key& above(double v) { lo = v; loOpen = true; return *this; }
    Key& atLeast(double v) { lo = v; loOpen = false; return *this; }
    Key& below(double v) { hi = v; hiOpen = true; return *this; }
    Key& atMost(double v) { hi = v; hiOpen = false; return *this; }
    Key& oneOf(std::vector<std::string> c) { choices = std::move(c); return *this; }
    Key& nonEmpty() { mustBeNonEmpty = true; return *this; }
    Key& of(Schema s);
};

//- The valid keys of one object; noun names them in messages ("key",
//  or "section" for the top level of the lbmImb2D case)
struct Schema
{
    std::vector<Key> keys;
    std::string noun = "key";

    std::vector<std::string> names() const;
    const Key* find(const std::string& name) const;
};

inline Key makeKey(std::string name, Type t)
{
    Key k;
    k.name = std::move(name);
    k.type = t;
    return k;
}
inline Key number(std::string n) { return makeKey(std::move(n), Type::number); }
inline Key integer(std::string n) { return makeKey(std::move(n), Type::integer); }
inline Key text(std::string n) { return makeKey(std::move(n), Type::string); }
inline Key flag(std::string n) { return makeKey(std::move(n), Type::boolean); }
inline Key list(std::string n) { return makeKey(std::move(n), Type::list); }
inline Key pair(std::string n) { return makeKey(std::move(n), Type::pair); }
inline Key object(std::string n, Schema s)
{
    Key k = makeKey(std::move(n), Type::object);
    k.of(std::move(s));
    return k;
}

//- path.key, or key at the top level (empty path)
std::string keyPath(const std::string& path, const std::string& key);

//- path[i]
std::string elementPath(const std::string& path, std::size_t i);

//- Checks that j is an object with the keys of s; j is at path (empty:
//  the top level).  Appends every problem to p; returns true if none was
//  added.
bool check
(
    const nlohmann::json& j, const Schema& s, const std::string& path,
    Problems& p
);

//- Checks one value against its key (as check() does for each key)
bool checkValue
(
    const nlohmann::json& v, const Key& k, const std::string& path,
    Problems& p
);

//- "unknown <what> 'value'; did you mean 'x'? (valid: ...)" at path, in
//  the wording of p (for names resolved by the caller, e.g. materials)
void unknownName
(
    const std::string& path, const std::string& what,
    const std::string& value, const std::vector<std::string>& valid,
    Problems& p
);

} // namespace io

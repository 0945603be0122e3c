// Random sequential addition of disks (RandomPacking.hpp)
#include "particles/RandomPacking.hpp"

#include "io/CaseError.hpp"

#include <cmath>
#include <random>
#include <sstream>

namespace lbm
{

std::vector<ParticleInput> randomPacking(const RandomPackingInput& in)
{
    if (!(in.diameter > 0.0) || in.count < 0 || !(in.lengthX > 0.0)
        || !(in.lengthY > 0.0))
    {
        throw CaseError("random packing: diameter, lengths > 0, count >= 0");
    }
    std::mt19937_64 rng(in.seed);
    auto uniform = [&rng]()
    {
        return static_cast<double>(rng() >> 11) * 0x1.0p-53;
    };
    const double r = 0.5 * in.diameter;
    const double mx = in.periodicX ? 0.0 : r + in.margin;
    const double my = in.periodicY ? 0.0 : r + in.margin;
    const double wx = in.lengthX - 2.0 * mx;
    const double wy = in.lengthY - 2.0 * my;
    const double s = in.diameter + in.minGap;
    std::vector<ParticleInput> out;
    if (wx <= 0.0 || wy <= 0.0)
    {
        throw CaseError("random packing: disks do not fit in the domain");
    }
    for (long k = 0; k < in.count; ++k)
    {
        bool placed = false;
        for (long a = 0; a < in.attemptsPerDisk && !placed; ++a)
        {
            const double x = mx + wx * uniform();
            const double y = my + wy * uniform();
            bool ok = true;
            for (const ParticleInput& p : out)
            {
                double dx = x - p.x;
                double dy = y - p.y;
                if (in.periodicX)
                {
                    dx -= in.lengthX * std::round(dx / in.lengthX);
                }
                if (in.periodicY)
                {
                    dy -= in.lengthY * std::round(dy / in.lengthY);
                }
                if (dx * dx + dy * dy < s * s)
                {
                    ok = false;
                    break;
                }
            }
            if (ok)
            {
                ParticleInput p;
                p.x = x;
                p.y = y;
                p.d = in.diameter;
                out.push_back(p);
                placed = true;
            }
        }
        if (!placed)
        {
            const double phi = out.size() * M_PI * r * r
                / (in.lengthX * in.lengthY);
            std::ostringstream os;
            os << "random packing: target of " << in.count << " disks is "
               << "unreachable by random sequential addition; placed "
               << out.size() << " (area fraction " << phi << ", RSA jams "
               << "near 0.547). Give a compacted packing in a particle file.";
            throw CaseError(os.str());
        }
    }
    return out;
}

} // namespace lbm

/*---------------------------------------------------------------------------*\
    AaLayout.cpp -- the AA pattern's two layouts: swapped <-> natural by an
    exact permutation of the populations (and the side buffer of the
    pressure ends), so that the state is always presented in the natural
    one.
\*---------------------------------------------------------------------------*/
#include "Simulation.hpp"

#include "boundary/GenericLinks.hpp"

#include <utility>

namespace lbm
{

using detail::linkSlots;

void Simulation::permuteLayout(bool toSwapped) const
{
    const Grid g = grid_;
    double* side = side_.data();
    #pragma omp parallel for schedule(static, PdfField::rowChunk) \
        if (g.size() > 8192)
    for (int y = 0; y < g.ny; ++y)
    {
        for (int x = 0; x < g.nx; ++x)
        {
            const std::size_t n = g.index(x, y);
            double* slot[9];
            linkSlots(pdf_, g, setup_.bc, side, x, y, slot);
            for (int i = 1; i < D2Q9::Q; ++i)
            {
                // Natural home of the population the nonlocal step puts
                // into slot[i]: f*_-i of this node
                double* home = pdf_.src(D2Q9::opposite(i)) + n;
                if (slot[i] == home)
                {
                    continue;  // wall: bounced back in place
                }
                const bool open = slot[i] >= side
                    && slot[i] < side + side_.size();
                if (open)
                {
                    if (toSwapped) { *slot[i] = *home; }
                    else { *home = *slot[i]; }
                }
                else if (i == 1 || i == 2 || i == 5 || i == 6)
                {
                    // Interior link: one swap serves this link and the
                    // opposite link of the source node (x - c_i, -i)
                    std::swap(*slot[i], *home);
                }
            }
        }
    }
}


void Simulation::naturalLayout() const
{
    if (swapped_)
    {
        permuteLayout(false);
        swapped_ = false;
    }
}

} // namespace lbm

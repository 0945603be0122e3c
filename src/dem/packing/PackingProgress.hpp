/*---------------------------------------------------------------------------*\
Class
    dem::PackingProgress

Description
    Progress lines of one long packing stage (growth, relaxation, settling)
    through PackingRequest::progress, at most one every
    PackingRequest::progressInterval seconds of wall time: the stage, the
    step, the stage's convergence measure and the time left, estimated from
    the steps done so far against the stage's length (fixed length: "about";
    an iteration or time limit: "at most").  Wall time only decides when a
    line is written, never what is computed, so packings stay deterministic.
\*---------------------------------------------------------------------------*/
#pragma once

#include "packing/Packing.hpp"

#include <chrono>
#include <cstdio>
#include <string>
#include <utility>

namespace dem
{

class PackingProgress
{
public:
    PackingProgress(const PackingRequest& r, std::string stage)
    :
        r_(r), stage_(std::move(stage)), start_(now()), last_(start_)
    {}

    //- Due for a line (cheap: call before building the measure)
    bool due() const
    {
        return r_.progress && seconds(last_) >= r_.progressInterval;
    }

    //- A line if due: done of limit steps (fixedLength: the stage always
    //  runs to the limit), measure as "name value (target ...)"
    void report
    (
        long done, long limit, bool fixedLength, const std::string& measure
    )
    {
        if (!due() || done <= 0) return;
        last_ = now();
        const double left = seconds(start_)*double(limit - done)/double(done);
        char line[160];
        std::snprintf
        (
            line, sizeof line, "step %ld of %s%ld, ", done,
            fixedLength ? "" : "at most ", limit
        );
        r_.progress(stage_ + ": " + line + measure + ", "
            + (fixedLength ? "about " : "at most ") + duration(left)
            + " left");
    }

    //- "42 s", "17 min", "5.2 h"
    static std::string duration(double seconds)
    {
        char text[32];
        if (seconds < 120.0)
        {
            std::snprintf(text, sizeof text, "%.0f s", seconds);
        }
        else if (seconds < 7200.0)
        {
            std::snprintf(text, sizeof text, "%.0f min", seconds/60.0);
        }
        else
        {
            std::snprintf(text, sizeof text, "%.1f h", seconds/3600.0);
        }
        return text;
    }

private:
    using Clock = std::chrono::steady_clock;
    static Clock::time_point now() { return Clock::now(); }
    static double seconds(Clock::time_point since)
    {
        return std::chrono::duration<double>(now() - since).count();
    }

    const PackingRequest& r_;
    std::string stage_;
    Clock::time_point start_, last_;
};

} // namespace dem

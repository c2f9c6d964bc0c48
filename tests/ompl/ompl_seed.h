#pragma once
// OMPL's random numbers from a fixed seed, so that the sampling planners and goal samplers a test
// runs draw the same states on every run (and a failure can be replayed). ompl::RNG::setSeed only
// takes effect before the first RNG exists, so it runs as the test program loads.

#include <ompl/util/RandomNumbers.h>

namespace aoctomap::test
{
    inline const bool kOmplSeeded = (::ompl::RNG::setSeed(20261217), true);
}  // namespace aoctomap::test

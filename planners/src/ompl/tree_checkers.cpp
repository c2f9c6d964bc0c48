#include "aoctomap/ompl/tree_checkers.h"

#include <ompl/util/Exception.h>

#include <cmath>
#include <limits>

namespace aoctomap::ompl_bridge
{
    namespace ob = ::ompl::base;

    namespace
    {
        template <int D>
        void checkArguments(const TreePtr<D> &tree, double robotRadius)
        {
            if (!tree)
                throw ::ompl::Exception("aoctomap: the tree is null");
            if (!(robotRadius >= 0) || !std::isfinite(robotRadius))
                throw ::ompl::Exception("aoctomap: the robot radius must be finite and >= 0, not " + std::to_string(robotRadius));
        }
    }  // namespace

    template <int D>
    TreeValidityChecker<D>::TreeValidityChecker(const ob::SpaceInformationPtr &si, TreePtr<D> tree, double robotRadius)
      : ob::StateValidityChecker(si)
      , tree_(std::move(tree))
      , robotRadius_(robotRadius)
      , position_(si->getStateSpace().get())
    {
        checkArguments<D>(tree_, robotRadius_);
        specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
    }

    template <int D>
    bool TreeValidityChecker<D>::isValid(const ob::State *state) const
    {
        const auto p = position_(state);
        return p.allFinite() && si_->satisfiesBounds(state) && !tree_->anyPointNear(p, robotRadius_);
    }

    template <int D>
    double TreeValidityChecker<D>::clearance(const ob::State *state) const
    {
        const auto nearest = tree_->nearest(position_(state));
        return nearest.found() ? nearest.distance - robotRadius_ : std::numeric_limits<double>::infinity();
    }

    template <int D>
    TreeMotionValidator<D>::TreeMotionValidator(const ob::SpaceInformationPtr &si, TreePtr<D> tree, double robotRadius)
      : ob::MotionValidator(si)
      , tree_(std::move(tree))
      , robotRadius_(robotRadius)
      , position_(si->getStateSpace().get())
    {
        checkArguments<D>(tree_, robotRadius_);
    }

    template <int D>
    bool TreeMotionValidator<D>::clear(const ob::State *s1, const ob::State *s2) const
    {
        // The bounds are a box and s1 is valid, so the segment stays inside when s2 does.
        const auto a = position_(s1), b = position_(s2);
        return a.allFinite() && b.allFinite() && si_->satisfiesBounds(s2) && !tree_->anyPointNearSegment(a, b, robotRadius_);
    }

    template <int D>
    bool TreeMotionValidator<D>::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        const bool ok = clear(s1, s2);
        ok ? ++valid_ : ++invalid_;
        return ok;
    }

    template <int D>
    bool TreeMotionValidator<D>::checkMotion(const ob::State *s1, const ob::State *s2,
                                             std::pair<ob::State *, double> &lastValid) const
    {
        if (checkMotion(s1, s2))
            return true;
        // Prefixes of a valid motion are valid, so the valid fraction is found by bisection.
        ob::State *probe = si_->allocState();
        double lo = 0, hi = 1;
        while (hi - lo > 1e-6)
        {
            const double mid = (lo + hi) / 2;
            si_->getStateSpace()->interpolate(s1, s2, mid, probe);
            (clear(s1, probe) ? lo : hi) = mid;
        }
        lastValid.second = lo;
        if (lastValid.first != nullptr)
            si_->getStateSpace()->interpolate(s1, s2, lo, lastValid.first);
        si_->freeState(probe);
        return false;
    }

    template class TreeValidityChecker<2>;
    template class TreeValidityChecker<3>;
    template class TreeMotionValidator<2>;
    template class TreeMotionValidator<3>;
}  // namespace aoctomap::ompl_bridge

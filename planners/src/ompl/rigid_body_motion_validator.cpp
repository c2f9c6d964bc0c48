#include "aoctomap/ompl/rigid_body_motion_validator.h"

#include "aoctomap/error.h"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>

namespace aoctomap::ompl_bridge
{
    namespace ob = ::ompl::base;

    template <int D>
    RigidBodyMotionValidator<D>::RigidBodyMotionValidator(const ob::SpaceInformationPtr &si,
                                                          std::shared_ptr<const RigidBodyValidityChecker<D>> checker)
      : ob::MotionValidator(si)
      , checker_(std::move(checker))
    {
        if (!checker_)
            throw InvalidArgument("aoctomap: the rigid body motion validator needs a checker, not null");
        margin_ = 1e-4 + 1e-6 * checker_->getTree()->domainSize();
    }

    template <int D>
    bool RigidBodyMotionValidator<D>::advance(const ob::State *s1, const ob::State *s2, double &clearUpTo,
                                              bool wantFraction) const
    {
        clearUpTo = 0;
        ob::State *state = si_->allocState();
        // A cheap look first: the end, then the states the space's resolution puts along the motion,
        // by collision tests (cheaper than distances). Most motions that fail, fail there. The end's
        // check also covers the bounds (the position runs along a segment, so both ends in the box
        // put the whole motion in it).
        bool seenHit = !checker_->isValid(s2);
        const unsigned segments = si_->getStateSpace()->validSegmentCount(s1, s2);
        for (unsigned k = 1; k < segments && !seenHit; ++k)
        {
            si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(k) / segments, state);
            seenHit = !checker_->isValid(state);
        }
        bool clear = false;
        if (!seenHit || wantFraction)
        {
            const double travel = checker_->maxPointTravel(s1, s2);
            // Towards a known hit the steps shrink as the body nears it; stopping within 1e-3 of
            // the motion's travel keeps the fraction close and spares the last, ever shorter steps.
            const double stopAt = seenHit ? std::max(margin_, 1e-3 * travel) : margin_;
            double t = 0;
            for (int step = 0; step < kMaxSteps; ++step)
            {
                si_->getStateSpace()->interpolate(s1, s2, t, state);
                const double clearance = checker_->clearance(state);
                if (!(clearance > stopAt))
                    break;
                // No point of the body reaches an obstacle before it has moved the clearance, less
                // half the margin for FCL's error (so a step is at least margin / 2 of travel).
                const double reach = travel > 0 ? (clearance - margin_ / 2) / travel : 1;
                if (t + reach >= 1)
                {
                    clearUpTo = 1;
                    clear = !seenHit;
                    break;
                }
                // The body there is still margin / 2 away: proved clear.
                t += reach;
                clearUpTo = t;
            }
        }
        si_->freeState(state);
        return clear;
    }

    template <int D>
    bool RigidBodyMotionValidator<D>::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        double clearUpTo = 0;
        const bool clear = advance(s1, s2, clearUpTo, false);
        (clear ? valid_ : invalid_)++;
        return clear;
    }

    template <int D>
    bool RigidBodyMotionValidator<D>::checkMotion(const ob::State *s1, const ob::State *s2,
                                                  std::pair<ob::State *, double> &lastValid) const
    {
        double clearUpTo = 0;
        const bool clear = advance(s1, s2, clearUpTo, true);
        if (!clear)
        {
            // Proved clear up to clearUpTo; the state there is the last one known valid.
            lastValid.second = std::min(clearUpTo, 1.0);
            if (lastValid.first != nullptr)
                si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
        }
        (clear ? valid_ : invalid_)++;
        return clear;
    }

    template class RigidBodyMotionValidator<2>;
    template class RigidBodyMotionValidator<3>;
}  // namespace aoctomap::ompl_bridge

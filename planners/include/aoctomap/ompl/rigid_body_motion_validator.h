#pragma once
// RigidBodyMotionValidator: a motion of a rigid body checked with no gap between the states it
// looks at, by conservative advancement. At a state whose clearance (FCL's distance from the body
// to the nearest leaf box) is c, no point of the body can reach an obstacle before it has moved c;
// RigidBodyValidityChecker::maxPointTravel bounds how far a point moves per unit of the motion, so
// the next state to look at is that far on. OMPL's DiscreteMotionValidator looks at states a fixed
// step apart, and a turning body can clip a corner between two of them.
//
// - A motion is valid iff every state along it, as the space interpolates it, is valid. A motion
//   that comes closer than a margin of 0.1 mm (plus 1e-6 of the tree's domain) to an obstacle
//   counts as a collision: libccd's distances on curved shapes are good to about 2e-5, so the
//   margin keeps an overestimate from letting a step through, and each step covers at least half
//   the margin. So does a motion that would take more than kMaxSteps states to prove clear (one
//   grazing an obstacle within a few margins for metres): the answer may be a false "invalid",
//   never a false "valid".
// - Cost: first collision tests at the space's validity-checking resolution (most motions that
//   fail, fail there), then a distance query per step. In open space a step covers the whole
//   motion; near obstacles steps shrink with the clearance.

#include "aoctomap/ompl/fcl_robot_checker.h"

#include <ompl/base/MotionValidator.h>

#include <memory>
#include <utility>

namespace aoctomap::ompl_bridge
{
    template <int D>
    class RigidBodyMotionValidator : public ::ompl::base::MotionValidator
    {
    public:
        static constexpr int kMaxSteps = 20000;

        /// Throws InvalidArgument for a null checker.
        RigidBodyMotionValidator(const ::ompl::base::SpaceInformationPtr &si,
                                 std::shared_ptr<const RigidBodyValidityChecker<D>> checker);

        bool checkMotion(const ::ompl::base::State *s1, const ::ompl::base::State *s2) const override;
        /// On failure, lastValid gets a fraction of the motion up to which it was proved clear (to
        /// within 1e-3 of the motion's travel of the first contact) and, if its state is not null,
        /// the state there.
        bool checkMotion(const ::ompl::base::State *s1, const ::ompl::base::State *s2,
                         std::pair<::ompl::base::State *, double> &lastValid) const override;

    private:
        /// Whether the motion is clear. With wantFraction, clearUpTo gets the fraction up to which
        /// it was proved clear (else it may stay 0 when a colliding state turned up first).
        bool advance(const ::ompl::base::State *s1, const ::ompl::base::State *s2, double &clearUpTo, bool wantFraction) const;

        std::shared_ptr<const RigidBodyValidityChecker<D>> checker_;
        double margin_ = 0;
    };

    extern template class RigidBodyMotionValidator<2>;
    extern template class RigidBodyMotionValidator<3>;
}  // namespace aoctomap::ompl_bridge

#pragma once
// The tree as OMPL sees it for a disc (2D) or sphere (3D) robot of radius r:
// - TreeValidityChecker: a state is valid iff it lies in the space's bounds and no point lies
//   within r of its position; clearance() is the exact distance to the nearest point minus r.
// - TreeMotionValidator: a motion is valid iff its end lies in the bounds and no point lies within
//   r of the straight segment between the positions (exact, no sampling along the motion: a wall
//   thinner than OMPL's discretisation step cannot be skipped).
// Both share one const tree; its queries are const, so several checkers may use it.

#include "aoctomap/ompl/state_position.h"
#include "aoctomap/tree/adaptive_tree.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <memory>

namespace aoctomap::ompl_bridge
{
    template <int D>
    using TreePtr = std::shared_ptr<const AdaptiveTree<D>>;

    /// For a disc (2D) or sphere (3D) robot of radius r: a state is valid iff it lies in the space's
    /// bounds and no point lies within r of its position.
    template <int D>
    class TreeValidityChecker : public ::ompl::base::StateValidityChecker
    {
    public:
        /// Throws ompl::Exception for an unsupported state space, a null tree or a negative radius.
        TreeValidityChecker(const ::ompl::base::SpaceInformationPtr &si, TreePtr<D> tree, double robotRadius);

        bool isValid(const ::ompl::base::State *state) const override;
        double clearance(const ::ompl::base::State *state) const override;

        const TreePtr<D> &getTree() const { return tree_; }
        double getRobotRadius() const { return robotRadius_; }

    private:
        TreePtr<D> tree_;
        double robotRadius_;
        StatePosition<D> position_;
    };

    /// For a disc (2D) or sphere (3D) robot of radius r: a motion is valid iff its end lies in the
    /// bounds and no point lies within r of the straight segment between the positions (exact, no
    /// sampling along the motion).
    template <int D>
    class TreeMotionValidator : public ::ompl::base::MotionValidator
    {
    public:
        TreeMotionValidator(const ::ompl::base::SpaceInformationPtr &si, TreePtr<D> tree, double robotRadius);

        bool checkMotion(const ::ompl::base::State *s1, const ::ompl::base::State *s2) const override;
        /// On failure, lastValid gets the last valid fraction of the motion (bisection to 1e-6 of the
        /// motion's length) and, if its state is not null, the state there.
        bool checkMotion(const ::ompl::base::State *s1, const ::ompl::base::State *s2,
                         std::pair<::ompl::base::State *, double> &lastValid) const override;

        const TreePtr<D> &getTree() const { return tree_; }
        double getRobotRadius() const { return robotRadius_; }

    private:
        bool clear(const ::ompl::base::State *s1, const ::ompl::base::State *s2) const;

        TreePtr<D> tree_;
        double robotRadius_;
        StatePosition<D> position_;
    };

    extern template class TreeValidityChecker<2>;
    extern template class TreeValidityChecker<3>;
    extern template class TreeMotionValidator<2>;
    extern template class TreeMotionValidator<3>;
}  // namespace aoctomap::ompl_bridge

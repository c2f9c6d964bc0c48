#pragma once
// TreeCellProjection: how OMPL's projection-based planners (KPIECE1, ProjEST, SBL, ...) see the
// tree: a state projects to its position (RealVector of dimension D, or the position of SE2/SE3),
// and the projection's cells are the tree's cells of one depth (default: its leaves), so the
// discretisation those planners keep coverage statistics on is the map's own grid. To put the tree
// to a planner: kpiece->setProjectionEvaluator(std::make_shared<TreeCellProjection<D>>(...)) (a
// default projection registered on a RealVectorStateSpace before setup() is replaced by the space's
// identity projection when the space is set up).

#include "aoctomap/ompl/state_position.h"
#include "aoctomap/tree/adaptive_tree.h"

#include <ompl/base/ProjectionEvaluator.h>

#include <memory>

namespace aoctomap::ompl_bridge
{
    template <int D>
    class TreeCellProjection : public ::ompl::base::ProjectionEvaluator
    {
    public:
        /// depth: the tree depth whose cell edge becomes the projection's cell size (-1: the tree's
        /// depth). Throws ompl::Exception for an unsupported space, a null tree or a depth out of range.
        TreeCellProjection(const ::ompl::base::StateSpace *space, std::shared_ptr<const AdaptiveTree<D>> tree, int depth = -1);

        unsigned int getDimension() const override { return D; }
        void project(const ::ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override;
        /// Cells of the tree's cell edge at the chosen depth on every axis.
        void defaultCellSizes() override;

    private:
        std::shared_ptr<const AdaptiveTree<D>> tree_;
        int depth_;
        StatePosition<D> position_;
    };

    extern template class TreeCellProjection<2>;
    extern template class TreeCellProjection<3>;
}  // namespace aoctomap::ompl_bridge

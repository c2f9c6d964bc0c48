#include "aoctomap/ompl/tree_projection.h"

#include <ompl/util/Exception.h>

#include <string>

namespace aoctomap::ompl_bridge
{
    template <int D>
    TreeCellProjection<D>::TreeCellProjection(const ::ompl::base::StateSpace *space, std::shared_ptr<const AdaptiveTree<D>> tree,
                                              int depth)
      : ::ompl::base::ProjectionEvaluator(space)
      , tree_(std::move(tree))
      , depth_(depth)
      , position_(space)
    {
        if (!tree_)
            throw ::ompl::Exception("TreeCellProjection: the tree is null");
        if (depth_ < 0)
            depth_ = tree_->depth();
        if (depth_ > AdaptiveTree<D>::kMaxDepth)
            throw ::ompl::Exception("TreeCellProjection: depth " + std::to_string(depth_) + " is beyond the tree's limit");
        defaultCellSizes();
    }

    template <int D>
    void TreeCellProjection<D>::project(const ::ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const
    {
        const auto p = position_(state);
        for (int a = 0; a < D; ++a)
            projection[a] = p[a];
    }

    template <int D>
    void TreeCellProjection<D>::defaultCellSizes()
    {
        cellSizes_.assign(D, tree_->cellSize(depth_));
    }

    template class TreeCellProjection<2>;
    template class TreeCellProjection<3>;
}  // namespace aoctomap::ompl_bridge

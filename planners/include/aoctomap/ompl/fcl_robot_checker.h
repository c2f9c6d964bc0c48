#pragma once
// RigidBodyValidityChecker: the tree as OMPL sees it for a rigid body (a box or a cylinder) that
// moves and turns, checked by FCL.
//
// - Obstacles: one FCL box per leaf of the tree, its NodeBoundary (the tight box of the leaf's
//   points), not its SplitBoundary cell. A leaf of a wall is a thin slab of its points, so a
//   doorway keeps the width the scan gives it instead of losing up to a cell on each side. The
//   boxes sit in a broadphase (fcl::DynamicAABBTreeCollisionManager) built once; a leaf holding a
//   single point is a box of zero size, which FCL's tests handle as the point itself.
// - 3D (SE3 state, 3D tree): the body's frame is the state's pose; a box is centred on it, a
//   cylinder is centred on it with its axis along the body's z.
// - 2D (SE2 state, 2D tree): the body is its footprint in the plane: a box is the rectangle of its
//   x and y sizes turned by the yaw, a cylinder the disc of its radius; a box's z size and a
//   cylinder's length are not used. (A 2D tree has no heights, so an extruded body would collide
//   exactly where its footprint does.)
// - A state is valid iff it lies in the space's bounds (its position; the body may reach past
//   them) and the body meets no leaf box. Contact within FCL's tolerance (about 1e-6 of the
//   shapes' size) may go either way.
// - Allocation: the body is built on the stack and the broadphase walk allocates nothing, so a valid
//   state of a box body costs no allocation. FCL itself allocates where its interface leaves no
//   choice: its box-box test fills a contact list for a pair that meets (one per invalid state), and
//   for a cylinder libccd's GJK allocates two small shape descriptions for every leaf box the
//   broadphase hands it. clearance() runs GJK on every pair too.
// - The leaves are read once, in the constructor: later changes of the tree are not seen. The
//   checker is safe to call from several threads (per-call state lives on the stack).

#include "aoctomap/ompl/state_position.h"
#include "aoctomap/ompl/tree_checkers.h"

#include <ompl/base/StateValidityChecker.h>

#include <Eigen/Core>

#include <memory>

namespace aoctomap::ompl_bridge
{
    /// The body's shape, in its own frame, all lengths in metres.
    struct RigidBody
    {
        enum class Shape
        {
            Box,
            Cylinder
        };
        Shape shape = Shape::Box;
        /// Box: full edge lengths along the body's x, y, z (as fcl::Box takes them).
        Eigen::Vector3d size = Eigen::Vector3d::Ones();
        /// Cylinder: radius, and full length along the body's z.
        double radius = 0, length = 0;

        static RigidBody box(const Eigen::Vector3d &size) { return {Shape::Box, size, 0, 0}; }
        static RigidBody cylinder(double radius, double length)
        {
            return {Shape::Cylinder, Eigen::Vector3d::Zero(), radius, length};
        }
    };

    template <int D>
    class RigidBodyValidityChecker : public ::ompl::base::StateValidityChecker
    {
    public:
        /// D = 2 needs an SE2 space, D = 3 an SE3 space. Throws InvalidArgument for another space, a
        /// null tree, or a size that is not finite and > 0 (in 2D the z size or length is not used
        /// and only has to be finite).
        RigidBodyValidityChecker(const ::ompl::base::SpaceInformationPtr &si, TreePtr<D> tree, const RigidBody &body);
        ~RigidBodyValidityChecker() override;

        bool isValid(const ::ompl::base::State *state) const override;
        /// Distance from the body to the nearest leaf box (FCL's GJK distance, to its tolerance);
        /// 0 when they touch or overlap, infinity when the tree has no points.
        double clearance(const ::ompl::base::State *state) const override;

        /// An upper bound of how far any point of the body moves along the motion from s1 to s2 as
        /// the space interpolates it (the position along the segment, the orientation along the
        /// shorter arc): the distance between the positions plus the turn's angle times the
        /// body's radius about its origin. RigidBodyMotionValidator steps by it.
        double maxPointTravel(const ::ompl::base::State *s1, const ::ompl::base::State *s2) const;

        const TreePtr<D> &getTree() const { return tree_; }
        const RigidBody &getBody() const { return body_; }
        /// The obstacle boxes in the broadphase: one per leaf.
        std::size_t getObstacleCount() const;

    private:
        struct Fcl;

        TreePtr<D> tree_;
        RigidBody body_;
        StatePosition<D> position_;
        std::unique_ptr<Fcl> fcl_;
    };

    extern template class RigidBodyValidityChecker<2>;
    extern template class RigidBodyValidityChecker<3>;
}  // namespace aoctomap::ompl_bridge

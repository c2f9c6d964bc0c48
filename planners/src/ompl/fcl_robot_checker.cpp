#include "aoctomap/ompl/fcl_robot_checker.h"

#include "aoctomap/error.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace aoctomap::ompl_bridge
{
    namespace ob = ::ompl::base;

    namespace
    {
        std::string listed(std::initializer_list<double> values)
        {
            std::ostringstream text;
            text << '(';
            for (auto it = values.begin(); it != values.end(); ++it)
                text << (it == values.begin() ? "" : ", ") << *it;
            text << ')';
            return text.str();
        }

        bool positive(double value)
        {
            return std::isfinite(value) && value > 0;
        }

        /// The body must have a size on every axis the dimension uses; an unused one must still be
        /// finite, so a NaN never hides in a shape.
        template <int D>
        void checkBody(const RigidBody &body)
        {
            if (body.shape == RigidBody::Shape::Box)
            {
                const Eigen::Vector3d &s = body.size;
                if (!positive(s.x()) || !positive(s.y()) || !(D == 2 ? std::isfinite(s.z()) : positive(s.z())))
                    throw InvalidArgument(std::string("aoctomap: the box's sizes must be finite and > 0 on ") +
                                          (D == 2 ? "x and y (z finite)" : "x, y and z") + ", not " +
                                          listed({s.x(), s.y(), s.z()}));
            }
            else if (body.shape == RigidBody::Shape::Cylinder)
            {
                if (!positive(body.radius))
                    throw InvalidArgument("aoctomap: the cylinder's radius must be finite and > 0, not " +
                                          std::to_string(body.radius));
                if (!(D == 2 ? std::isfinite(body.length) : positive(body.length)))
                    throw InvalidArgument(std::string("aoctomap: the cylinder's length must be finite") +
                                          (D == 2 ? "" : " and > 0") + ", not " + std::to_string(body.length));
            }
            else
                throw InvalidArgument("aoctomap: unknown rigid body shape " + std::to_string(static_cast<int>(body.shape)));
        }

        /// The space, once it is known to be SE2 (D = 2) or SE3 (D = 3): the body needs an orientation.
        template <int D>
        const ob::StateSpace *rigidBodySpace(const ob::SpaceInformationPtr &si)
        {
            const ob::StateSpace *space = si ? si->getStateSpace().get() : nullptr;
            if (space == nullptr || space->getType() != (D == 2 ? ob::STATE_SPACE_SE2 : ob::STATE_SPACE_SE3))
                throw InvalidArgument(std::string("aoctomap: a rigid body in ") +
                                      (D == 2 ? "2D needs an SE2" : "3D needs an SE3") + " state space, not '" +
                                      (space ? space->getName() : std::string("none")) + "'");
            return space;
        }

        struct CollisionQuery
        {
            const fcl::CollisionRequestd *request;
            fcl::CollisionResultd *result;
            bool hit = false;
        };

        bool collisionCandidate(fcl::CollisionObjectd *a, fcl::CollisionObjectd *b, void *data)
        {
            auto &query = *static_cast<CollisionQuery *>(data);
            query.result->clear();
            query.hit = fcl::collide(a, b, *query.request, *query.result) > 0;
            return query.hit;  // the first hit decides
        }

        struct DistanceQuery
        {
            fcl::DistanceRequestd request;
            fcl::DistanceResultd result;  // keeps the least distance over the pairs it is given
        };

        bool distanceCandidate(fcl::CollisionObjectd *a, fcl::CollisionObjectd *b, void *data, double &distance)
        {
            auto &query = *static_cast<DistanceQuery *>(data);
            fcl::distance(a, b, query.request, query.result);
            distance = query.result.min_distance;
            return distance <= 0;  // touching: nothing can be nearer
        }
    }  // namespace

    template <int D>
    struct RigidBodyValidityChecker<D>::Fcl
    {
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;
        fcl::DynamicAABBTreeCollisionManagerd manager;
        fcl::CollisionRequestd request;  // one contact, none of its details: a yes or no
        RigidBody body;
        /// 2D: every box spans z in [-slab / 2, slab / 2], so boxes meet in 3D iff their footprints do.
        double slab = 1;

        Fcl(const AdaptiveTree<D> &tree, const RigidBody &shape)
          : body(shape)
          , slab(tree.domainSize())
        {
            obstacles.reserve(tree.leafCount());
            tree.forEachLeaf([&](typename AdaptiveTree<D>::NodeIndex leaf) {
                const auto &box = tree.node(leaf).nodeBoundary;
                Eigen::Vector3d size = Eigen::Vector3d::Constant(slab), centre = Eigen::Vector3d::Zero();
                size.template head<D>() = box.sizes();
                centre.template head<D>() = box.center();
                fcl::Transform3d pose = fcl::Transform3d::Identity();
                pose.translation() = centre;
                obstacles.push_back(std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(size), pose));
            });
            std::vector<fcl::CollisionObjectd *> objects;
            objects.reserve(obstacles.size());
            for (const auto &object : obstacles)
                objects.push_back(object.get());
            manager.registerObjects(objects);
            manager.setup();
        }

        /// Calls visit(object) with the body as an FCL object at the pose. The shape is built on the
        /// stack for each query and given to FCL through a shared_ptr that owns nothing:
        /// CollisionObject's constructor writes its shape's local AABB, so a shape kept in the
        /// checker would be written by every thread that checks a state.
        template <typename Visit>
        void atPose(const fcl::Transform3d &pose, Visit &&visit) const
        {
            const auto with = [&](auto shape) {
                fcl::CollisionObjectd object(std::shared_ptr<fcl::CollisionGeometryd>(std::shared_ptr<void>(), &shape), pose);
                visit(object);
            };
            if (body.shape == RigidBody::Shape::Box)
                with(fcl::Boxd(body.size.x(), body.size.y(), D == 2 ? slab : body.size.z()));
            else
                with(fcl::Cylinderd(body.radius, D == 2 ? slab : body.length));
        }

        bool collides(const fcl::Transform3d &pose) const
        {
            if (obstacles.empty())
                return false;
            // The result's contact list keeps its capacity between calls: no allocation per hit.
            thread_local fcl::CollisionResultd result;
            CollisionQuery query{&request, &result};
            atPose(pose, [&](fcl::CollisionObjectd &object) { manager.collide(&object, &query, collisionCandidate); });
            return query.hit;
        }

        double distance(const fcl::Transform3d &pose) const
        {
            if (obstacles.empty())
                return std::numeric_limits<double>::infinity();
            DistanceQuery query;
            atPose(pose, [&](fcl::CollisionObjectd &object) { manager.distance(&object, &query, distanceCandidate); });
            // libccd reports overlap as a negative distance without a depth.
            return std::max(0.0, query.result.min_distance);
        }
    };

    namespace
    {
        template <int D>
        fcl::Transform3d poseOf(const ob::State *state)
        {
            fcl::Transform3d pose = fcl::Transform3d::Identity();
            if constexpr (D == 2)
            {
                const auto *s = state->as<ob::SE2StateSpace::StateType>();
                pose.linear() = Eigen::AngleAxisd(s->getYaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
                pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), 0);
            }
            else
            {
                const auto *s = state->as<ob::SE3StateSpace::StateType>();
                const auto &q = s->rotation();
                // satisfiesBounds() has checked the quaternion's norm to 1e-9; normalising keeps the
                // rotation exact anyway.
                pose.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
                pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
            }
            return pose;
        }
    }  // namespace

    template <int D>
    RigidBodyValidityChecker<D>::RigidBodyValidityChecker(const ob::SpaceInformationPtr &si, TreePtr<D> tree,
                                                          const RigidBody &body)
      : ob::StateValidityChecker(si)
      , tree_(std::move(tree))
      , body_(body)
      , position_(rigidBodySpace<D>(si))
    {
        if (!tree_)
            throw InvalidArgument("aoctomap: the tree is null");
        checkBody<D>(body_);
        fcl_ = std::make_unique<Fcl>(*tree_, body_);
        specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::APPROXIMATE;
    }

    template <int D>
    RigidBodyValidityChecker<D>::~RigidBodyValidityChecker() = default;

    template <int D>
    std::size_t RigidBodyValidityChecker<D>::getObstacleCount() const
    {
        return fcl_->obstacles.size();
    }

    template <int D>
    bool RigidBodyValidityChecker<D>::isValid(const ob::State *state) const
    {
        return position_(state).allFinite() && si_->satisfiesBounds(state) && !fcl_->collides(poseOf<D>(state));
    }

    template <int D>
    double RigidBodyValidityChecker<D>::clearance(const ob::State *state) const
    {
        return fcl_->distance(poseOf<D>(state));
    }

    template <int D>
    double RigidBodyValidityChecker<D>::maxPointTravel(const ob::State *s1, const ob::State *s2) const
    {
        const fcl::Transform3d a = poseOf<D>(s1), b = poseOf<D>(s2);
        // 2D: the footprint turns about z, so only its extent in the plane moves, and a disc turning
        // about its centre covers the same ground throughout.
        const double radius = body_.shape == RigidBody::Shape::Box
                                  ? 0.5 * (D == 2 ? body_.size.template head<2>().norm() : body_.size.norm())
                                  : (D == 2 ? 0.0 : std::hypot(body_.radius, body_.length / 2));
        const double turn = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();  // in [0, pi]
        return (b.translation() - a.translation()).norm() + turn * radius;
    }

    template class RigidBodyValidityChecker<2>;
    template class RigidBodyValidityChecker<3>;
}  // namespace aoctomap::ompl_bridge

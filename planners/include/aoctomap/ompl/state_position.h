#pragma once
// Where a state is, for the checkers and the planner: the state of a RealVectorStateSpace of
// dimension D, or the position of an SE2 (D = 2) / SE3 (D = 3) state. The robot is a disc or sphere
// around that position, so orientation does not matter to these checks.

#include <ompl/base/StateSpace.h>

#include <Eigen/Core>

namespace aoctomap::ompl_bridge
{
    template <int D>
    class StatePosition
    {
    public:
        using Vector = Eigen::Matrix<double, D, 1>;

        /// Throws ompl::Exception for any other kind of space.
        explicit StatePosition(const ::ompl::base::StateSpace *space);

        Vector operator()(const ::ompl::base::State *state) const;
        /// Sets the position of a state, leaving an SE2/SE3 orientation as it is.
        void set(::ompl::base::State *state, const Vector &position) const;

        /// Whether the space is one of the kinds above (RealVector of dimension D, SE2 or SE3).
        static bool supports(const ::ompl::base::StateSpace *space);

    private:
        enum class Kind
        {
            RealVector,
            SE2,
            SE3
        };
        Kind kind_ = Kind::RealVector;
    };

    extern template class StatePosition<2>;
    extern template class StatePosition<3>;
}  // namespace aoctomap::ompl_bridge

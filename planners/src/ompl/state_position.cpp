#include "aoctomap/ompl/state_position.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/util/Exception.h>

#include <string>

namespace aoctomap::ompl_bridge
{
    namespace ob = ::ompl::base;

    template <int D>
    bool StatePosition<D>::supports(const ob::StateSpace *space)
    {
        if (space == nullptr)
            return false;
        if (space->getType() == ob::STATE_SPACE_REAL_VECTOR)
            return static_cast<int>(space->getDimension()) == D;
        return D == 2 ? space->getType() == ob::STATE_SPACE_SE2 : space->getType() == ob::STATE_SPACE_SE3;
    }

    template <int D>
    StatePosition<D>::StatePosition(const ob::StateSpace *space)
    {
        if (!supports(space))
            throw ::ompl::Exception("aoctomap: the state space must be RealVector of dimension " + std::to_string(D) +
                                    (D == 2 ? " or SE2" : " or SE3") + ", not '" +
                                    (space ? space->getName() : std::string("none")) + "'");
        kind_ = space->getType() == ob::STATE_SPACE_REAL_VECTOR ? Kind::RealVector : D == 2 ? Kind::SE2 : Kind::SE3;
    }

    template <int D>
    typename StatePosition<D>::Vector StatePosition<D>::operator()(const ob::State *state) const
    {
        Vector p;
        switch (kind_)
        {
        case Kind::RealVector:
        {
            const double *values = state->as<ob::RealVectorStateSpace::StateType>()->values;
            for (int a = 0; a < D; ++a)
                p[a] = values[a];
            break;
        }
        case Kind::SE2:
        {
            const auto *s = state->as<ob::SE2StateSpace::StateType>();
            p[0] = s->getX();
            p[1] = s->getY();
            break;
        }
        case Kind::SE3:
        {
            const auto *s = state->as<ob::SE3StateSpace::StateType>();
            p[0] = s->getX();
            p[1] = s->getY();
            p[D - 1] = s->getZ();
            break;
        }
        }
        return p;
    }

    template <int D>
    void StatePosition<D>::set(ob::State *state, const Vector &p) const
    {
        switch (kind_)
        {
        case Kind::RealVector:
            for (int a = 0; a < D; ++a)
                state->as<ob::RealVectorStateSpace::StateType>()->values[a] = p[a];
            break;
        case Kind::SE2:
            state->as<ob::SE2StateSpace::StateType>()->setXY(p[0], p[1]);
            break;
        case Kind::SE3:
            state->as<ob::SE3StateSpace::StateType>()->setXYZ(p[0], p[1], p[D - 1]);
            break;
        }
    }

    template class StatePosition<2>;
    template class StatePosition<3>;
}  // namespace aoctomap::ompl_bridge

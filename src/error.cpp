#include "aoctomap/error.h"

namespace aoctomap
{
    namespace
    {
        std::string locate(const std::string &file, ParseError::Unit unit, std::size_t position)
        {
            switch (unit)
            {
            case ParseError::Unit::Line:
                return file + ":" + std::to_string(position) + ": ";
            case ParseError::Unit::Byte:
                return file + ": byte " + std::to_string(position) + ": ";
            case ParseError::Unit::None:
                break;
            }
            return file + ": ";
        }
    }  // namespace

    ParseError::ParseError(std::string file, Unit unit, std::size_t position, const std::string &message)
      : Error(locate(file, unit, position) + message)
      , file_(std::move(file))
      , unit_(unit)
      , position_(position)
    {
    }
}  // namespace aoctomap

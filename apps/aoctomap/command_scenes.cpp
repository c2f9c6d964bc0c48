#include "cli.h"
namespace aoctomap::cli
{
    int commandPerlin(const std::vector<std::string> &) { return 1; }
    int commandShapes(const std::vector<std::string> &) { return 1; }
}

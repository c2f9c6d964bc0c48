#pragma once
// Paths shared by the tests: the public data set (skipped when absent) and a scratch folder.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace aoctomap::test
{
    inline std::string dataPath(const std::string &relative)
    {
        return std::string(AOCTOMAP_DATA_DIR) + "/" + relative;
    }

    /// Skips the calling test when the shared data set is not next to the checkout.
    inline bool haveData(const std::string &relative)
    {
        return std::filesystem::exists(dataPath(relative));
    }

    inline std::string tmpPath(const std::string &name)
    {
        return std::string(AOCTOMAP_TEST_TMP) + "/" + name;
    }
}  // namespace aoctomap::test

#define AOCTOMAP_REQUIRE_DATA(relative)                                                     \
    do                                                                                      \
    {                                                                                       \
        if (!::aoctomap::test::haveData(relative))                                          \
            GTEST_SKIP() << "shared data not found: " << ::aoctomap::test::dataPath(relative); \
    } while (0)

#pragma once
// Paths shared by the tests: the data in the repository, the full public data set the long suite
// reads, and a scratch folder.
//
// Every test outside the long suite reads tests/data, which is part of the repository, so a fresh
// clone runs the whole suite with nothing skipped. The long suite (ctest label `long`, built with
// AOCTOMAP_LONG_SUITE=1) reads the full set at AOCTOMAP_DATA_DIR: it skips when that folder is
// absent, and fails when the folder is there but a file it needs is not.

#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#ifndef AOCTOMAP_LONG_SUITE
#define AOCTOMAP_LONG_SUITE 0
#endif

namespace aoctomap::test
{
    constexpr bool kLongSuite = AOCTOMAP_LONG_SUITE != 0;

    /// A file of the data in the repository (tests/data).
    inline std::string dataPath(const std::string &relative)
    {
        return std::string(AOCTOMAP_TEST_DATA_DIR) + "/" + relative;
    }

    /// A file of the full public data set (the long suite only).
    inline std::string fullDataPath(const std::string &relative)
    {
        return std::string(AOCTOMAP_DATA_DIR) + "/" + relative;
    }

    inline bool haveFullData()
    {
        return std::filesystem::is_directory(AOCTOMAP_DATA_DIR);
    }

    /// Where the staged-data checks read a file: the full set in the long suite, the repository's
    /// copy otherwise.
    inline std::string stagedPath(const std::string &relative)
    {
        return kLongSuite ? fullDataPath(relative) : dataPath(relative);
    }

    /// The entries of a list of staged files that this suite checks: all of them in the long
    /// suite, those with a copy in the repository (inRepo) otherwise.
    template <typename Case, std::size_t N>
    std::vector<Case> stagedCases(const Case (&all)[N])
    {
        std::vector<Case> cases;
        for (const Case &c : all)
            if (kLongSuite || c.inRepo)
                cases.push_back(c);
        return cases;
    }

    inline std::string tmpPath(const std::string &name)
    {
        return std::string(AOCTOMAP_TEST_TMP) + "/" + name;
    }

    /// tmpPath(name), with anything an earlier run left there removed.
    inline std::string freshTmpPath(const std::string &name)
    {
        const std::string path = tmpPath(name);
        std::filesystem::remove_all(path);
        return path;
    }

    /// A file's bytes ("" when it cannot be read).
    inline std::string slurp(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }
}  // namespace aoctomap::test

/// In the long suite: skips the calling test when the full data set is absent, fails it when the
/// set is there but lacks the file. Outside it: nothing (the file is in the repository).
#define AOCTOMAP_REQUIRE_STAGED(relative)                                                                                        \
    do                                                                                                                           \
    {                                                                                                                            \
        if (::aoctomap::test::kLongSuite && !::aoctomap::test::haveFullData())                                                   \
            GTEST_SKIP() << "the full data set is not at " AOCTOMAP_DATA_DIR " (set AOCTOMAP_DATA_DIR)";                         \
        ASSERT_TRUE(std::filesystem::exists(::aoctomap::test::stagedPath(relative)))                                             \
            << ::aoctomap::test::stagedPath(relative) << " is missing";                                                          \
    } while (0)

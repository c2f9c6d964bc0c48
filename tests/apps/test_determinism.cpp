// Determinism: the same inputs and seed give byte-identical outputs, whatever the thread count.
// Run through the command-line tool, as a user would compare two runs.

#include "cli_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <vector>

using aoctomap::test::runTool;
using aoctomap::test::slurp;
using aoctomap::test::tmpPath;

namespace
{
    /// The CSV without the given columns (by header name): times differ between runs.
    std::string withoutColumns(const std::string &csv, const std::vector<std::string> &drop)
    {
        std::istringstream in(csv);
        std::string line, out;
        std::vector<bool> keep;
        while (std::getline(in, line))
        {
            std::vector<std::string> fields;
            std::istringstream cells(line);
            for (std::string field; std::getline(cells, field, ',');)
                fields.push_back(field);
            if (keep.empty())
                for (const std::string &name : fields)
                    keep.push_back(std::find(drop.begin(), drop.end(), name) == drop.end());
            for (std::size_t i = 0; i < fields.size(); ++i)
                if (i >= keep.size() || keep[i])
                    out += fields[i] + ',';
            out += '\n';
        }
        return out;
    }

    void expectSameFile(const std::string &a, const std::string &b)
    {
        const std::string x = slurp(a), y = slurp(b);
        ASSERT_FALSE(x.empty()) << a;
        EXPECT_TRUE(x == y) << a << " and " << b << " differ";
    }
}  // namespace

TEST(Determinism, CloudsTreesAndDownsamplingForAnyThreadCount)
{
    // 200k points: above the size from which the tree build and the downsampling use threads.
    const std::string cloud = tmpPath("det_perlin.pcd"), again = tmpPath("det_perlin_again.pcd");
    ASSERT_EQ(runTool("perlin --seed 5 --points 200000 --out " + cloud).status, 0);
    ASSERT_EQ(runTool("perlin --seed 5 --points 200000 --out " + again).status, 0);
    expectSameFile(cloud, again);

    const std::string bt1 = tmpPath("det_1.bt"), bt2 = tmpPath("det_2.bt");
    ASSERT_EQ(runTool("tree --in " + cloud + " --leaf 0.5 --threads 1 --out " + bt1).status, 0);
    ASSERT_EQ(runTool("tree --in " + cloud + " --leaf 0.5 --threads 2 --out " + bt2).status, 0);
    expectSameFile(bt1, bt2);

    const std::string d1 = tmpPath("det_down_1.ply"), d2 = tmpPath("det_down_2.ply");
    ASSERT_EQ(runTool("downsample --in " + cloud + " --out " + d1 + " --threads 1").status, 0);
    ASSERT_EQ(runTool("downsample --in " + cloud + " --out " + d2 + " --threads 2").status, 0);
    expectSameFile(d1, d2);
}

TEST(Determinism, PathsAndExperimentTables)
{
    const std::string p1 = tmpPath("det_path_1.csv"), p2 = tmpPath("det_path_2.csv");
    ASSERT_EQ(runTool("plan --scene perlin:3 --cell 3 --path " + p1).status, 0);
    ASSERT_EQ(runTool("plan --scene perlin:3 --cell 3 --path " + p2).status, 0);
    expectSameFile(p1, p2);

    const std::string e1 = tmpPath("det_exp_1.csv"), e2 = tmpPath("det_exp_2.csv");
    ASSERT_EQ(runTool("experiment perlin --maps 3 --cells 3 --threads 1 --csv " + e1).status, 0);
    ASSERT_EQ(runTool("experiment perlin --maps 3 --cells 3 --threads 2 --csv " + e2).status, 0);
    const std::vector<std::string> times{"time_ms", "grid_ms"};
    const std::string a = withoutColumns(slurp(e1), times), b = withoutColumns(slurp(e2), times);
    EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 3);
    EXPECT_EQ(a, b);
}

// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/nn/EnsembleModel.h"
#include "ompl_portfolio/nn/GnnModel.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include "support/TempDirectory.h"

#include <gtest/gtest.h>

#include <string>

using namespace ompl_portfolio;

namespace
{
    const std::vector<std::string> kPlanners{"RRT", "RRTConnect"};

    std::string member(std::uint64_t seed, PredictionTask task = PredictionTask::Regress,
                       const std::vector<std::string> &planners = kPlanners, int splitSeed = 1)
    {
        GnnArchitecture a;
        a.edgeConv = {{6}, {4}};
        a.head = {5};
        a.outputs = static_cast<int>(planners.size());
        GnnModel model(a, GraphOptions{}, task, planners);
        model.network().initialize(seed);
        model.trainingJson = R"({"data_fingerprint":"abc","split_seed":)" + std::to_string(splitSeed) +
                             R"(,"test_fraction":0.2,"validation_fraction":0.1})";
        return model.toText();
    }

    void expectErrorMentioning(const std::vector<std::string> &texts, const std::string &needle)
    {
        std::vector<std::string> origins;
        for (std::size_t i = 0; i < texts.size(); ++i)
            origins.push_back("m" + std::to_string(i) + ".json");
        try
        {
            EnsembleModel::fromMembers(texts, origins);
            ADD_FAILURE() << "ensemble accepted; expected an error mentioning " << needle;
        }
        catch (const Error &e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    }
} // namespace

TEST(EnsembleModel, PredictsTheMembersMeanAndSurvivesARoundTrip)
{
    const std::vector<std::string> texts{member(1), member(2), member(3)};
    const EnsembleModel ensemble = EnsembleModel::fromMembers(texts, {"a", "b", "c"});
    EXPECT_EQ(ensemble.size(), 3u);
    EXPECT_EQ(ensemble.planners(), kPlanners);
    const Scene scene = Nav2dGenerator().generate(8, 2).scene();
    std::vector<double> expected(2, 0.0);
    for (const std::string &text : texts)
    {
        const std::vector<double> s = GnnModel::fromText(text, "member").predict(scene);
        for (std::size_t p = 0; p < 2; ++p)
            expected[p] += s[p] / 3.0;
    }
    const std::vector<double> got = ensemble.predict(scene);
    for (std::size_t p = 0; p < 2; ++p)
        EXPECT_NEAR(got[p], expected[p], 1e-12);

    test::TempDirectory dir;
    ensemble.save(dir.file("e.json"));
    const std::unique_ptr<RuntimePredictor> loaded = loadPredictor(dir.file("e.json"));
    EXPECT_EQ(loaded->predict(scene), got);
    EXPECT_TRUE(loaded->predictsTime());
    EXPECT_EQ(EnsembleModel::load(dir.file("e.json")).toText(), ensemble.toText());
}

TEST(EnsembleModel, RejectsMembersThatDoNotFitWithTheirName)
{
    expectErrorMentioning({member(1)}, "at least two");
    expectErrorMentioning({member(1), member(2, PredictionTask::Classify)}, "m1.json");
    expectErrorMentioning({member(1), member(2, PredictionTask::Regress, {"RRTConnect", "RRT"})}, "m1.json");
    expectErrorMentioning({member(1), member(2, PredictionTask::Regress, kPlanners, 7)}, "split_seed");
    std::string damaged = member(2);
    damaged[damaged.size() / 2] = damaged[damaged.size() / 2] == '1' ? '2' : '1';
    expectErrorMentioning({member(1), damaged}, "m1.json");
}

TEST(EnsembleModel, DamagedEnsembleFileIsAClearError)
{
    const EnsembleModel ensemble = EnsembleModel::fromMembers({member(1), member(2)}, {"a", "b"});
    std::string text = ensemble.toText();
    text.resize(text.size() / 2);
    try
    {
        EnsembleModel::fromText(text, "half.json");
        ADD_FAILURE() << "truncated ensemble loaded";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("half.json"), std::string::npos) << e.what();
    }
}

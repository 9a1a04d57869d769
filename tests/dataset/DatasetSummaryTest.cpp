// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/dataset/DatasetSummary.h"

#include "ompl_portfolio/problems/ArmGenerator.h"
#include "support/Problems.h"
#include "support/TempDirectory.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

namespace
{
    using namespace ompl_portfolio;
    using test::openProblem;
    using test::recordOf;
    using test::runOf;

    /// Three problems, planners A and B, timeout 1 s; every time is exact in binary so the
    /// expected sums below are exact too.
    ///   p1: A exact 0.25, 0.5 -> mean 0.375;  B exact 0.125, approximate (wall 0.75) -> (0.125 + 1) / 2 =
    ///   0.5625 p2: A timeout 1.0, timeout 1.0, killed (wall 2.0) -> mean 1.0;  B exact 0.5, 0.25 -> 0.375
    ///   p3: A timeout, timeout;  B censored, censored -> unsolved by both
    /// Over the solved problems p1, p2: A total 1.375, B total 0.9375 -> SBS is B;
    /// VBS = 0.375 (A on p1) + 0.375 (B on p2) = 0.75.
    void fillDatabase(LabelDatabase &db)
    {
        db.setMeta("timeout_s", std::to_string(1.0));
        db.addProblems(
            {recordOf(openProblem("p1")), recordOf(openProblem("p2")), recordOf(openProblem("p3"))});
        db.begin();
        db.insertRun(runOf("p1", "A", 0, RunStatus::Exact, 0.25));
        db.insertRun(runOf("p1", "A", 1, RunStatus::Exact, 0.5));
        db.insertRun(runOf("p1", "B", 0, RunStatus::Exact, 0.125));
        db.insertRun(runOf("p1", "B", 1, RunStatus::Approximate, 0.75));
        db.insertRun(runOf("p2", "A", 0, RunStatus::Timeout, 1.0));
        db.insertRun(runOf("p2", "A", 1, RunStatus::Timeout, 1.0));
        db.insertRun(runOf("p2", "A", 2, RunStatus::Killed, 2.0));
        db.insertRun(runOf("p2", "B", 0, RunStatus::Exact, 0.5));
        db.insertRun(runOf("p2", "B", 1, RunStatus::Exact, 0.25));
        db.insertRun(runOf("p3", "A", 0, RunStatus::Timeout, 1.0));
        db.insertRun(runOf("p3", "A", 1, RunStatus::Timeout, 1.0));
        db.insertRun(runOf("p3", "B", 0, RunStatus::Censored, 1.0));
        db.insertRun(runOf("p3", "B", 1, RunStatus::Censored, 1.0));
        db.commit();
    }

    TEST(DatasetSummary, HandFilledDatabase)
    {
        const test::TempDirectory dir;
        LabelDatabase db(dir.file("labels.db"), LabelDatabase::Mode::Create);
        fillDatabase(db);

        const DatasetSummary s = summarize(db);
        EXPECT_EQ(s.problems, 3U);
        EXPECT_EQ(s.labelledProblems, 3U);
        EXPECT_EQ(s.runs, 13U);
        EXPECT_EQ(s.planners, (std::vector<std::string>{"A", "B"}));
        EXPECT_EQ(s.minRunsPerProblemPlanner, 2);
        EXPECT_EQ(s.winners, (std::map<std::string, std::size_t>{{"A", 1}, {"B", 1}}));
        EXPECT_EQ(s.unsolvedProblems, 1U);
        EXPECT_EQ(s.sbs, "B");
        EXPECT_DOUBLE_EQ(s.sbsTotalSeconds, 0.9375);
        EXPECT_DOUBLE_EQ(s.oracleTotalSeconds, 0.75);
        EXPECT_DOUBLE_EQ(s.totalSeconds.at("A"), 1.375);
        EXPECT_DOUBLE_EQ(s.totalSeconds.at("B"), 0.9375);
        EXPECT_DOUBLE_EQ(s.solvedRunFraction.at("A"), 2.0 / 7.0);
        EXPECT_DOUBLE_EQ(s.solvedRunFraction.at("B"), 3.0 / 6.0);
        EXPECT_DOUBLE_EQ(s.timeoutSeconds, 1.0);
    }

    TEST(DatasetSummary, JsonCarriesTheSummary)
    {
        const test::TempDirectory dir;
        LabelDatabase db(dir.file("labels.db"), LabelDatabase::Mode::Create);
        fillDatabase(db);
        const auto j = nlohmann::json::parse(toJson(summarize(db)));
        EXPECT_EQ(j.at("problems"), 3);
        EXPECT_EQ(j.at("labelled_problems"), 3);
        EXPECT_EQ(j.at("runs"), 13);
        EXPECT_EQ(j.at("planners"), nlohmann::json::array({"A", "B"}));
        EXPECT_EQ(j.at("min_runs_per_problem_planner"), 2);
        EXPECT_EQ(j.at("winners"), (nlohmann::json{{"A", 1}, {"B", 1}}));
        EXPECT_EQ(j.at("unsolved_problems"), 1);
        EXPECT_EQ(j.at("sbs"), "B");
        EXPECT_DOUBLE_EQ(j.at("sbs_total_s").get<double>(), 0.9375);
        EXPECT_DOUBLE_EQ(j.at("oracle_total_s").get<double>(), 0.75);
        EXPECT_DOUBLE_EQ(j.at("sbs_oracle_ratio").get<double>(), 1.25);
        EXPECT_DOUBLE_EQ(j.at("timeout_s").get<double>(), 1.0);
    }

    TEST(DatasetSummary, HalfLabelledProblemIsLeftOutOfTheComparison)
    {
        const test::TempDirectory dir;
        LabelDatabase db(dir.file("labels.db"), LabelDatabase::Mode::Create);
        fillDatabase(db);
        // p4 has runs of A only: counted as labelled, but it must not make A win or count in totals.
        db.addProblems({recordOf(openProblem("p4"))});
        db.begin();
        db.insertRun(runOf("p4", "A", 0, RunStatus::Exact, 0.0625));
        db.commit();

        const DatasetSummary s = summarize(db);
        EXPECT_EQ(s.problems, 4U);
        EXPECT_EQ(s.labelledProblems, 4U);
        EXPECT_EQ(s.minRunsPerProblemPlanner, 0); // B has no run on p4
        EXPECT_EQ(s.winners.at("A"), 1U);
        EXPECT_EQ(s.unsolvedProblems, 1U);
        EXPECT_DOUBLE_EQ(s.totalSeconds.at("A"), 1.375);
        EXPECT_DOUBLE_EQ(s.oracleTotalSeconds, 0.75);
    }

    TEST(DatasetSummary, EmptyDatabase)
    {
        const test::TempDirectory dir;
        const LabelDatabase db(dir.file("labels.db"), LabelDatabase::Mode::Create);
        const DatasetSummary s = summarize(db);
        EXPECT_EQ(s.problems, 0U);
        EXPECT_EQ(s.runs, 0U);
        EXPECT_TRUE(s.planners.empty());
        EXPECT_EQ(s.minRunsPerProblemPlanner, 0);
        EXPECT_EQ(s.sbs, "");
        EXPECT_EQ(s.oracleTotalSeconds, 0.0);
    }

    // Arm problems name their scene family (generator.scene): info counts winners per family.
    TEST(DatasetSummary, WinnersPerSceneFamily)
    {
        const test::TempDirectory dir;
        LabelDatabase db(dir.file("labels.db"), LabelDatabase::Mode::Create);
        db.setMeta("timeout_s", std::to_string(1.0));
        std::vector<ProblemRecord> records;
        std::vector<std::string> scenes;
        for (std::uint64_t index : {0U, 2U, 16U}) // scene families 0, 1, 0 of the generator
        {
            const auto problem = std::make_shared<ArmFamilyProblem>(ArmGenerator().generate(5, index));
            records.push_back(ProblemRecord{problem, problem->toJsonLine()});
            scenes.push_back(nlohmann::json::parse(records.back().line)["generator"]["scene"].get<std::string>());
        }
        ASSERT_EQ(scenes[0], scenes[2]);
        ASSERT_NE(scenes[0], scenes[1]);
        db.addProblems(records);
        db.begin();
        const std::string id0 = records[0].problem->id(), id1 = records[1].problem->id(), id2 = records[2].problem->id();
        db.insertRun(runOf(id0, "A", 0, RunStatus::Exact, 0.25));
        db.insertRun(runOf(id0, "B", 0, RunStatus::Exact, 0.5));
        db.insertRun(runOf(id1, "A", 0, RunStatus::Exact, 0.5));
        db.insertRun(runOf(id1, "B", 0, RunStatus::Exact, 0.125));
        db.insertRun(runOf(id2, "A", 0, RunStatus::Timeout, 1.0));
        db.insertRun(runOf(id2, "B", 0, RunStatus::Timeout, 1.0));
        db.commit();

        const DatasetSummary s = summarize(db);
        ASSERT_EQ(s.sceneFamilies.size(), 2U);
        const SceneFamilySummary &first = s.sceneFamilies.at(scenes[0]);
        EXPECT_EQ(first.comparedProblems, 2U);
        EXPECT_EQ(first.unsolvedProblems, 1U);
        EXPECT_EQ(first.winners, (std::map<std::string, std::size_t>{{"A", 1}}));
        EXPECT_EQ(first.sbs(), "A");
        EXPECT_DOUBLE_EQ(first.sbsOracleRatio(), 1.0);
        const SceneFamilySummary &second = s.sceneFamilies.at(scenes[1]);
        EXPECT_EQ(second.winners, (std::map<std::string, std::size_t>{{"B", 1}}));
        EXPECT_EQ(second.sbs(), "B");
        const auto j = nlohmann::json::parse(toJson(s));
        EXPECT_EQ(j["scene_families"][scenes[1]]["sbs"], "B");

        // Lines without a scene family (nav2d) give none.
        const test::TempDirectory other;
        LabelDatabase plain(other.file("labels.db"), LabelDatabase::Mode::Create);
        fillDatabase(plain);
        EXPECT_TRUE(summarize(plain).sceneFamilies.empty());
        EXPECT_FALSE(nlohmann::json::parse(toJson(summarize(plain))).contains("scene_families"));
    }
} // namespace

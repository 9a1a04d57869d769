// SPDX-License-Identifier: BSD-3-Clause
// Label database rows through the validating reader: the input is SQL (one statement per line)
// run against a valid database, which the library then opens and summarises as info, train and
// evaluate do. Every accepted database must give finite statistics.
#include "FuzzTarget.h"

#include "ompl_portfolio/dataset/DatasetSummary.h"
#include "ompl_portfolio/dataset/LabelDatabase.h"
#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include <ompl/util/Console.h>
#include <sqlite3.h>

#include <cmath>
#include <sstream>

#include <unistd.h>

namespace
{
    std::string templateDatabase()
    {
        // Inputs rename planners freely; the reader's warning about each unregistered name is no
        // finding, and printing thousands of them would only slow the run.
        ompl::msg::noOutputHandler();
        const std::string path = "/tmp/ompl_portfolio_fuzz_labels_" + std::to_string(::getpid()) + ".template.db";
        ::unlink(path.c_str());
        ompl_portfolio::LabelDatabase db(path, ompl_portfolio::LabelDatabase::Mode::Create);
        db.setMeta("timeout_s", std::to_string(1.0));
        std::vector<ompl_portfolio::ProblemRecord> records;
        for (std::uint64_t i = 0; i < 2; ++i)
        {
            const auto problem = ompl_portfolio::Nav2dGenerator().generate(1, i);
            records.push_back({ompl_portfolio::makeNav2dFamilyProblem(problem), ompl_portfolio::toJsonLine(problem)});
        }
        db.addProblems(records);
        db.begin();
        for (const auto &record : records)
            for (const char *planner : {"RRT", "PRM"})
                for (int i = 0; i < 2; ++i)
                {
                    ompl_portfolio::RunRecord run;
                    run.problemId = record.problem->id();
                    run.planner = planner;
                    run.runIndex = i;
                    run.seed = 7;
                    run.status = i == 0 ? ompl_portfolio::RunStatus::Exact : ompl_portfolio::RunStatus::Timeout;
                    run.wallSeconds = i == 0 ? 0.25 : 1.0;
                    run.cpuSeconds = run.wallSeconds;
                    run.timeoutSeconds = 1.0;
                    db.insertRun(run);
                }
        db.commit();
        return path;
    }
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const std::string source = templateDatabase();
    static const std::string path = "/tmp/ompl_portfolio_fuzz_labels_" + std::to_string(::getpid()) + ".db";
    {
        // A fresh copy of the valid database, then the input's statements on it.
        ::unlink(path.c_str());
        sqlite3 *from = nullptr, *to = nullptr;
        sqlite3_open_v2(source.c_str(), &from, SQLITE_OPEN_READONLY, nullptr);
        sqlite3_open(path.c_str(), &to);
        sqlite3_backup *backup = sqlite3_backup_init(to, "main", from, "main");
        sqlite3_backup_step(backup, -1);
        sqlite3_backup_finish(backup);
        sqlite3_exec(to, "PRAGMA journal_mode=DELETE", nullptr, nullptr, nullptr);
        std::istringstream lines(std::string(reinterpret_cast<const char *>(data), size));
        std::string statement;
        while (std::getline(lines, statement))
            sqlite3_exec(to, statement.c_str(), nullptr, nullptr, nullptr); // failures are inputs too
        sqlite3_close(to);
        sqlite3_close(from);
    }
    ompl_portfolio::fuzz::expectCleanRejection(
        [&]
        {
            const ompl_portfolio::LabelDatabase db(path, ompl_portfolio::LabelDatabase::Mode::ReadOnly);
            const ompl_portfolio::DatasetSummary summary = ompl_portfolio::summarize(db);
            const ompl_portfolio::RuntimeDataset dataset = ompl_portfolio::loadDataset(db);
            for (const auto &problem : dataset.problems)
                for (double seconds : problem.meanSeconds)
                    if (!std::isfinite(seconds) || seconds < 0)
                    {
                        std::fprintf(stderr, "finding: a validated database gives mean time %g\n", seconds);
                        std::abort();
                    }
            static_cast<void>(summary);
        },
        path.c_str());
    return 0;
}

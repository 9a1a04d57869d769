// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/baselines/SimpleBaselines.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Strings.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/eval/EvaluationPlots.h"
#include "ompl_portfolio/eval/PortfolioEvaluation.h"
#include "ompl_portfolio/planning/PortfolioPlanner.h"
#include "ompl_portfolio/planning/RacePlanner.h"
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/problems/SensedProblem.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace ompl_portfolio::cli
{
    namespace
    {
        /// How many of `problems` (dataset indices) `record` puts outside (its own state space).
        std::size_t countOutside(const Applicability &record, const RuntimeDataset &dataset,
                                 const std::vector<std::size_t> &problems)
        {
            std::size_t outside = 0;
            for (std::size_t i : problems)
                outside += record.outsideReason(dataset.problems[i].problem->scene(), record.stateSpace).empty() ? 0 : 1;
            return outside;
        }

        /// `row` as a PortfolioPlanner would pick: on the problems `record` puts outside, its
        /// fallback planner (the model's single best) instead of the model's choice.
        MethodScores withFallbackOutside(const MethodScores &row, const Applicability &record,
                                         const std::string &fallback, const RuntimeDataset &dataset,
                                         const std::vector<std::size_t> &problems)
        {
            MethodScores m = row;
            m.name = row.name + " with fallback";
            m.ranksProblems = false; // fallback rows hold ranks, not times
            m.table2Note = "picks, not times: the model's row where the applicability record accepts the "
                           "scene, the fallback planner where it does not";
            for (std::size_t k = 0; k < problems.size(); ++k)
                if (!record.outsideReason(dataset.problems[problems[k]].problem->scene(), record.stateSpace).empty())
                    for (std::size_t p = 0; p < dataset.planners.size(); ++p)
                        m.scores[k][p] = dataset.planners[p] == fallback ? -1.0 : 1.0;
            return m;
        }

        /// A row label for a model file: its stem, made unique.
        std::string uniqueName(const std::string &path, const std::vector<MethodScores> &methods)
        {
            const std::string stem = std::filesystem::path(path).stem().string();
            std::string name = stem;
            for (int n = 2;; ++n)
            {
                const bool taken = std::any_of(methods.begin(), methods.end(),
                                               [&](const MethodScores &m) { return m.name == name; });
                if (!taken)
                    return name;
                name = stem + " #" + std::to_string(n);
            }
        }
    } // namespace

    void addEvaluateCommand(CLI::App &app)
    {
        struct Options
        {
            std::string db, out;
            std::vector<std::string> models;
            bool json{false};
            std::uint64_t seed{1};
            std::optional<std::uint64_t> splitSeed;
            int repetitions{5};
            std::size_t resamples{1000};
            std::string table3Planner{"RRTConnect"};
            std::string split{"test"};
            std::string execution;
            bool mirrorAverage{false};
            bool sensed{false};
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand(
            "evaluate", "Tables I-III: per-problem planner selection, easiest-problem selection and TAMP "
                        "sequence selection on the held-out split, against the oracle, SBS, random and "
                        "least obstacles");
        cmd->add_option("--db", o->db, "Label database")->required();
        cmd->add_option("--models", o->models, "Model files, comma-separated (all trained on one split)")
            ->required()
            ->delimiter(',');
        cmd->add_option("--out", o->out, "Directory for report.md, evaluation.json and the plots (.svg)")
            ->required();
        cmd->add_flag("--json", o->json, "Print the evaluation as one JSON object on stdout");
        cmd->add_option("--seed", o->seed,
                        "Seed of the bootstrap, random baseline, tie-breaks and Table II draws")
            ->capture_default_str();
        cmd->add_option("--split-seed", o->splitSeed,
                        "Split seed (default: the one recorded in the first model)");
        cmd->add_option("--timing-repetitions", o->repetitions,
                        "predict() calls per problem; the median is the selection overhead")
            ->check(CLI::Range(1, 1000))
            ->capture_default_str();
        cmd->add_option("--resamples", o->resamples, "Bootstrap resamples over problems")
            ->check(CLI::Range(1, 100000))
            ->capture_default_str();
        cmd->add_option("--split", o->split,
                        "Problems the tables cover: test (held-out; the report) or validation (for "
                        "choosing hyper-parameters without looking at the test split)")
            ->check(CLI::IsMember({"test", "validation"}))
            ->capture_default_str();
        cmd->add_option("--table3-planner", o->table3Planner,
                        "Planner whose true times Table III (TAMP sequences) sums")
            ->capture_default_str();
        cmd->add_option(
            "--execution", o->execution,
            "Output directory of `ompl_portfolio benchmark` (holding benchmark.db) with real runs of "
            "the portfolio, its children and the race: adds the execution section");
        cmd->add_flag("--mirror-average", o->mirrorAverage,
                      "nav2d: also score each model made mirror-invariant by construction, the mean of "
                      "its scores over the problem and its three mirror images (a row 'NAME (mirror "
                      "mean)')");
        cmd->add_flag("--sensed", o->sensed,
                      "Also score each model on the held-out problems as a simulated depth camera sees "
                      "them (3 viewpoints, 320 x 240, 2 mm noise, seed 1; octree and segmentation at their "
                      "defaults, an arm's self filter): a row 'NAME (sensed)', picks scored with the true "
                      "labels");
        cmd->callback(
            [o]
            {
                std::vector<ModelRecord> records;
                for (const std::string &path : o->models)
                    records.push_back(readModelRecord(path));
                requireSameSplit(records);
                std::vector<std::unique_ptr<RuntimePredictor>> predictors;
                for (const std::string &path : o->models)
                    predictors.push_back(loadPredictor(path));

                const LabelDatabase db(o->db, LabelDatabase::Mode::ReadOnly);
                const RuntimeDataset everything = loadDataset(db);
                for (const ModelRecord &r : records)
                    for (const std::string &planner : r.planners)
                        if (std::find(everything.planners.begin(), everything.planners.end(), planner) ==
                            everything.planners.end())
                            throw Error("model '" + r.path + "' predicts planner '" + planner +
                                        "', which has no runs in database '" + o->db +
                                        "' (it has: " + joined(everything.planners, ", ") + ")");
                const RuntimeDataset dataset = loadDataset(db, records.front().planners);
                // Checked before the models score every problem, which takes a while.
                if (std::find(dataset.planners.begin(), dataset.planners.end(), o->table3Planner) ==
                    dataset.planners.end())
                    throw Error("--table3-planner '" + o->table3Planner +
                                "' is not among the evaluated planners (" + joined(dataset.planners, ", ") +
                                ") of database '" + o->db + "'");
                std::optional<ExecutionResults> execution;
                if (!o->execution.empty())
                {
                    // Read first: a bad benchmark directory fails before the long part.
                    std::vector<std::string> methods = dataset.planners;
                    methods.push_back(kPortfolioPlannerName);
                    methods.push_back(kRacePlannerName);
                    execution = readExecutionResults(o->execution, methods);
                }

                EvaluationSetup setup;
                setup.database = o->db;
                setup.dataFingerprint = dataset.fingerprint;
                setup.planners = dataset.planners;
                setup.timeoutSeconds = dataset.timeoutSeconds;
                setup.splitSeed = o->splitSeed.value_or(records.front().splitSeed);
                setup.testFraction = records.front().testFraction;
                setup.validationFraction = records.front().validationFraction;
                setup.timingRepetitions = o->repetitions;
                DatasetSplit split =
                    splitByProblem(dataset, setup.splitSeed, setup.testFraction, setup.validationFraction);
                // Every table reads split.test; model selection swaps in the validation problems.
                if (o->split == "validation")
                {
                    split.test = split.validation;
                    setup.notes.push_back("tables cover the validation split (" +
                                          std::to_string(split.validation.size()) +
                                          " problems), not the held-out test split");
                }
                if (split.test.empty())
                    throw Error("database '" + o->db + "' has no held-out (test) problems for split seed " +
                                std::to_string(setup.splitSeed) + " (" +
                                std::to_string(dataset.problems.size()) + " problems, test fraction " +
                                std::to_string(setup.testFraction) + ")");
                setup.trainProblems = split.train.size();
                setup.validationProblems = split.validation.size();
                setup.testProblems = split.test.size();
                if (setup.splitSeed != records.front().splitSeed)
                    setup.notes.push_back("split seed " + std::to_string(setup.splitSeed) +
                                          " differs from the models' " +
                                          std::to_string(records.front().splitSeed) +
                                          ": held-out problems may be training problems of the models");
                for (const ModelRecord &r : records)
                    if (!r.dataFingerprint.empty() && r.dataFingerprint != dataset.fingerprint)
                        setup.notes.push_back("model '" + r.path + "' was trained on data " +
                                              r.dataFingerprint + ", not this database's " +
                                              dataset.fingerprint);
                setup.command = "ompl_portfolio evaluate --db " + o->db + " --models " +
                                joined(o->models, ",") + " --out " + o->out + " --seed " +
                                std::to_string(o->seed) + " --split-seed " + std::to_string(setup.splitSeed) +
                                " --timing-repetitions " + std::to_string(o->repetitions) + " --resamples " +
                                std::to_string(o->resamples) + " --table3-planner " + o->table3Planner +
                                (o->split == "test" ? "" : " --split " + o->split) +
                                (o->execution.empty() ? "" : " --execution " + o->execution) +
                                (o->mirrorAverage ? " --mirror-average" : "") + (o->sensed ? " --sensed" : "");
                if (execution)
                    compareWithLabels(*execution, dataset, split.test);
                if (o->mirrorAverage)
                    for (std::size_t i : split.test)
                        if (!asNav2d(*dataset.problems[i].problem))
                            throw Error("--mirror-average needs nav2d problems; database '" + o->db +
                                        "' holds problem '" + dataset.problems[i].problem->id() +
                                        "' of family '" + dataset.problems[i].problem->family() + "'");

                EvaluationOptions options;
                options.seed = o->seed;
                options.bootstrapResamples = o->resamples;
                options.table3Planner = o->table3Planner;

                std::vector<MethodScores> methods;
                methods.push_back(oracleScores(dataset, split.test));
                const SingleBestPredictor sbs = SingleBestPredictor::fromTraining(dataset, split.train);
                MethodScores single = scoreWithPredictor(sbs, "", dataset, split.test, o->repetitions);
                single.name = "SBS (" + dataset.planners[sbs.fixedRanking().front()] + ")";
                single.kind = "sbs";
                single.source.clear();
                single.table2Note = "one fixed planner, no opinion on problems";
                methods.push_back(std::move(single));
                // The held-out problems as a depth sensor shows them (labels and planning unchanged).
                std::optional<RuntimeDataset> sensed;
                if (o->sensed)
                {
                    std::fprintf(stderr, "evaluate: sensing %zu held-out scenes\n", split.test.size());
                    sensed = dataset;
                    for (std::size_t i : split.test)
                    {
                        const ProblemPtr &problem = dataset.problems[i].problem;
                        sensed->problems[i].problem =
                            withSensedObstacles(problem, senseProblem(*problem, SensingParameters()).obstacles);
                    }
                }
                std::vector<MethodScores> sensedRows, calibratedRows;
                // Every model row with its predictor, for the symmetry section.
                std::vector<std::unique_ptr<MirrorAveragedPredictor>> averaged;
                std::vector<std::pair<const RuntimePredictor *, std::size_t>> modelRows; // predictor, record
                std::vector<std::string> modelNames;
                for (std::size_t m = 0; m < predictors.size(); ++m)
                {
                    MethodScores scores = scoreWithPredictor(*predictors[m], records[m].path, dataset,
                                                             split.test, o->repetitions);
                    scores.name = uniqueName(records[m].path, methods);
                    scores.kind = records[m].kind;
                    scores.task = records[m].task;
                    if (!scores.ranksProblems)
                        scores.table2Note =
                            "a classifier: its scores (-log P(fastest)) rank planners within a "
                            "problem, not problems";
                    modelNames.push_back(scores.name);
                    modelRows.emplace_back(predictors[m].get(), m);
                    const std::string name = scores.name, note = scores.table2Note;
                    if (records[m].hasSwitch())
                        calibratedRows.push_back(withCalibratedRanking(scores, records[m].applicability, dataset.planners));
                    if (sensed)
                    {
                        MethodScores seen = scoreWithPredictor(*predictors[m], records[m].path, *sensed,
                                                               split.test, o->repetitions);
                        seen.name = name + " (sensed)";
                        seen.kind = records[m].kind;
                        seen.task = records[m].task;
                        seen.table2Note = note;
                        if (records[m].hasSwitch())
                            calibratedRows.push_back(
                                withCalibratedRanking(seen, records[m].applicability, dataset.planners));
                        std::optional<MethodScores> safe;
                        if (records[m].hasApplicability)
                            safe = withFallbackOutside(seen, records[m].applicability,
                                                       predictors[m]->singleBestPlanner(), *sensed, split.test);
                        sensedRows.push_back(std::move(seen));
                        if (safe)
                            sensedRows.push_back(std::move(*safe));
                        if (records[m].hasApplicability)
                            setup.notes.push_back(
                                std::to_string(countOutside(records[m].applicability, *sensed, split.test)) + " of " +
                                                  std::to_string(split.test.size()) +
                                                  " sensed scenes are outside the applicability record of '" +
                                                  records[m].path + "' (a PortfolioPlanner falls back there; "
                                                  "the sensed rows score the model's picks anyway)");
                    }
                    methods.push_back(std::move(scores));
                    if (!o->mirrorAverage)
                        continue;
                    averaged.push_back(std::make_unique<MirrorAveragedPredictor>(*predictors[m]));
                    MethodScores mean = scoreWithPredictor(*averaged.back(), records[m].path, dataset,
                                                           split.test, o->repetitions);
                    mean.name = name + " (mirror mean)";
                    mean.kind = records[m].kind;
                    mean.task = records[m].task;
                    mean.table2Note = note;
                    modelNames.push_back(mean.name);
                    modelRows.emplace_back(averaged.back().get(), m);
                    methods.push_back(std::move(mean));
                }
                for (MethodScores &row : sensedRows)
                    methods.push_back(std::move(row));
                for (MethodScores &row : calibratedRows)
                    methods.push_back(std::move(row));
                const LeastObstaclesPredictor fewest(dataset.planners);
                MethodScores least = scoreWithPredictor(fewest, "", dataset, split.test, o->repetitions);
                least.name = "Least obstacles";
                least.kind = "least-obstacles";
                least.ranksProblems = true;
                methods.push_back(std::move(least));
                const RandomPredictor random(dataset.planners, o->seed);
                MethodScores chance = scoreWithPredictor(random, "", dataset, split.test, o->repetitions);
                chance.name = "Random";
                chance.kind = "random";
                chance.ranksProblems = true;
                methods.push_back(std::move(chance));

                EvaluationReport report =
                    evaluatePortfolio(dataset, split, std::move(methods), std::move(setup), options);
                report.execution = std::move(execution);
                // Only nav2d problems have mirror images; for other families the section is absent.
                for (std::size_t row = 0; row < modelRows.size(); ++row)
                    if (std::optional<MirrorSymmetry> symmetry = mirrorSymmetry(
                            *modelRows[row].first, records[modelRows[row].second].path, dataset, split.test))
                    {
                        symmetry->method = modelNames[row];
                        report.symmetry.push_back(std::move(*symmetry));
                    }
                std::error_code ec;
                std::filesystem::create_directories(o->out, ec);
                if (ec)
                    throw Error("cannot create output directory '" + o->out + "': " + ec.message());
                const std::string json = evaluationJson(report);
                writeFileAtomically((std::filesystem::path(o->out) / "evaluation.json").string(), json + "\n",
                                    "evaluation");
                writeFileAtomically((std::filesystem::path(o->out) / "report.md").string(),
                                    evaluationMarkdown(report), "report");
                const std::vector<EvaluationPlot> plots = evaluationPlots(report);
                for (const EvaluationPlot &plot : plots)
                    writeFileAtomically((std::filesystem::path(o->out) / plot.file).string(), plot.svg,
                                        "plot");
                if (o->json)
                {
                    std::printf("%s\n", json.c_str());
                    return;
                }
                for (const SelectionRow &r : report.table1.rows)
                    std::printf(
                        "%-24s total %8.3f s  with overhead %8.3f s  gap closed %6.3f  accuracy %.3f\n",
                        r.method.c_str(), r.totalSeconds, r.totalWithOverheadSeconds, r.gapClosed.value,
                        r.accuracy.value);
                for (const MirrorSymmetry &r : report.symmetry)
                    std::printf("mirrored %-15s choice changed %5.1f%%  largest score spread mean %.3f  "
                                "median %.3f\n",
                                r.method.c_str(), 100.0 * r.choiceChangedFraction(), r.meanLargestSpread,
                                r.medianLargestSpread);
                if (report.execution)
                    for (const ExecutionMethod &m : report.execution->methods)
                        std::printf("executed %-15s wall %8.3f s  CPU %8.3f s  solved %5.1f%%\n",
                                    m.method.c_str(), m.wallSeconds, m.cpuSeconds,
                                    100.0 * m.solvedFraction());
                std::printf("wrote %s/report.md, %s/evaluation.json and %zu plots (.svg)\n", o->out.c_str(),
                            o->out.c_str(), plots.size());
            });
    }
} // namespace ompl_portfolio::cli

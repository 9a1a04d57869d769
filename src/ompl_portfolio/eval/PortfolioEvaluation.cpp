// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/eval/PortfolioEvaluation.h"

#include "ompl_portfolio/baselines/SimpleBaselines.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Strings.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/core/Hash.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/eval/EvaluationPlots.h"
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/dataset/DatasetSummary.h"
#include "ompl_portfolio/dataset/SelectionMetrics.h"

#include "../core/JsonNesting.h"
#include "ExecutionJson.h"
#include "ReportNumbers.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace ompl_portfolio
{
    using report::fixed;
    using report::median;
    namespace
    {
        /// Independent tie-breaking stream of one method in one table.
        SplitMix64 tieStream(std::uint64_t seed, const std::string &table, const std::string &method)
        {
            return SplitMix64(mix64(seed ^ fnv1a64(table + "/" + method)));
        }

        double nanIfNone(const std::optional<double> &value)
        {
            return value ? *value : std::numeric_limits<double>::quiet_NaN();
        }

        void checkCoverage(const MethodScores &m, std::size_t problems, std::size_t planners)
        {
            if (m.scores.size() != problems || m.overheadSeconds.size() != problems)
                throw Error("evaluation: method '" + m.name + "' has scores for " +
                            std::to_string(m.scores.size()) + " problems, expected " +
                            std::to_string(problems));
            for (const auto &s : m.scores)
                if (s.size() != planners)
                    throw Error("evaluation: method '" + m.name + "' has " + std::to_string(s.size()) +
                                " scores per problem, expected " + std::to_string(planners));
        }
    } // namespace

    ModelRecord readModelRecord(const std::string &path)
    {
        const std::string text = readFile(path, "model");
        const auto fail = [&](const std::string &what) -> void
        { throw Error("model '" + path + "': " + what); };
        try
        {
            requireJsonNesting(text);
        }
        catch (const Error &e)
        {
            fail(e.what());
        }
        const auto j = nlohmann::json::parse(text, nullptr, false);
        if (!j.is_object())
            fail("not a JSON object");
        ModelRecord r;
        r.path = path;
        for (const char *key : {"kind", "task"})
            if (!j.contains(key) || !j[key].is_string())
                fail(std::string("field '") + key + "' missing or not a string");
        r.kind = j["kind"].get<std::string>();
        r.task = j["task"].get<std::string>();
        if (!j.contains("planners") || !j["planners"].is_array())
            fail("field 'planners' missing or not an array");
        for (const auto &name : j["planners"])
        {
            if (!name.is_string())
                fail("field 'planners' holds a non-string");
            r.planners.push_back(name.get<std::string>());
        }
        if (!j.contains("training") || !j["training"].is_object())
            fail("field 'training' missing or not an object");
        const auto &t = j["training"];
        if (!t.contains("split_seed") || !t["split_seed"].is_number_unsigned())
            fail("field 'training.split_seed' missing or not a non-negative integer");
        for (const char *key : {"test_fraction", "validation_fraction"})
            if (!t.contains(key) || !t[key].is_number())
                fail(std::string("field 'training.") + key + "' missing or not a number");
        r.splitSeed = t["split_seed"].get<std::uint64_t>();
        r.testFraction = t["test_fraction"].get<double>();
        r.validationFraction = t["validation_fraction"].get<double>();
        if (t.contains("data_fingerprint") && t["data_fingerprint"].is_string())
            r.dataFingerprint = t["data_fingerprint"].get<std::string>();
        r.hasApplicability = applicabilityOfModel(text, path, r.applicability);
        return r;
    }

    void requireSameSplit(const std::vector<ModelRecord> &records)
    {
        for (const ModelRecord &r : records)
        {
            const ModelRecord &first = records.front();
            const auto describe = [](const ModelRecord &m)
            {
                char buffer[160];
                std::snprintf(
                    buffer, sizeof buffer, "split seed %llu, test fraction %g, validation fraction %g",
                    static_cast<unsigned long long>(m.splitSeed), m.testFraction, m.validationFraction);
                return std::string(buffer);
            };
            if (r.splitSeed != first.splitSeed || r.testFraction != first.testFraction ||
                r.validationFraction != first.validationFraction)
                throw Error("models were trained on different splits: '" + first.path + "' (" +
                            describe(first) + ") and '" + r.path + "' (" + describe(r) + ")");
        }
    }

    MethodScores scoreWithPredictor(const RuntimePredictor &predictor, const std::string &origin,
                                    const RuntimeDataset &dataset, const std::vector<std::size_t> &problems,
                                    int repetitions)
    {
        if (repetitions < 1)
            throw Error("evaluation: timing repetitions must be at least 1, got " +
                        std::to_string(repetitions));
        const std::vector<std::string> &own = predictor.planners();
        std::vector<std::size_t> column; // dataset planner d -> predictor score index
        for (const std::string &name : dataset.planners)
        {
            const auto it = std::find(own.begin(), own.end(), name);
            if (it == own.end() || own.size() != dataset.planners.size())
                throw Error("model '" + origin + "' predicts planners {" + joined(own) +
                            "} but the evaluation uses {" + joined(dataset.planners) + "}");
            column.push_back(static_cast<std::size_t>(it - own.begin()));
        }
        MethodScores m;
        m.source = origin;
        m.ranksProblems = predictor.predictsTime();
        std::vector<double> times(static_cast<std::size_t>(repetitions));
        for (std::size_t i : problems)
        {
            const Scene scene = dataset.problems.at(i).problem->scene();
            std::vector<double> raw;
            for (double &t : times)
            {
                const auto start = std::chrono::steady_clock::now();
                raw = predictor.predict(scene);
                t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            }
            std::vector<double> scores(column.size());
            for (std::size_t d = 0; d < column.size(); ++d)
                scores[d] = raw.at(column[d]);
            m.scores.push_back(std::move(scores));
            m.overheadSeconds.push_back(median(times));
        }
        return m;
    }

    MethodScores withCalibratedRanking(const MethodScores &model, const Applicability &record,
                                       const std::vector<std::string> &planners)
    {
        MethodScores m = model;
        m.name = model.name + " (calibrated, margin " + switchMarginText(record.switchMargin) + ")";
        for (std::vector<double> &scores : m.scores)
        {
            // The record's clamp first, as the PortfolioPlanner does; an absurd prediction (which
            // the planner would not use) keeps its scores.
            std::vector<double> clamped = scores;
            if (!model.ranksProblems || record.clampLogSeconds(clamped, planners).empty())
                scores = clamped;
            record.rankingScores(scores, planners, model.ranksProblems);
        }
        // The ranking reorders planners within a problem; its scores are no longer times.
        m.ranksProblems = false;
        m.table2Note = "the model's row as the PortfolioPlanner ranks it: it changes picks within a problem, "
                       "not predicted times (Table II: see the model's own row)";
        return m;
    }

    MethodScores oracleScores(const RuntimeDataset &dataset, const std::vector<std::size_t> &problems)
    {
        MethodScores m;
        m.name = "Oracle";
        m.kind = "oracle";
        m.ranksProblems = true;
        for (std::size_t i : problems)
        {
            m.scores.push_back(dataset.problems.at(i).meanSeconds);
            m.overheadSeconds.push_back(0.0);
        }
        return m;
    }

    SelectionTable selectionTable(const RuntimeDataset &dataset, const DatasetSplit &split,
                                  const std::vector<MethodScores> &methods, const EvaluationOptions &options)
    {
        const std::size_t planners = dataset.planners.size();
        SelectionTable table;
        std::vector<std::size_t> solvable; // positions in split.test
        for (std::size_t k = 0; k < split.test.size(); ++k)
        {
            const LabelledProblem &lp = dataset.problems.at(split.test[k]);
            if (lp.anySolved())
                solvable.push_back(k);
            else
                table.unsolved.push_back(lp.problem->id());
        }
        if (solvable.empty())
            throw Error("evaluation: no held-out problem is solved by any planner (" +
                        std::to_string(split.test.size()) + " held-out problems)");
        table.solvableProblems = solvable.size();
        table.solvable = solvable;
        const std::size_t sbs = singleBestRanking(dataset, split.train).front();
        table.sbsPlanner = dataset.planners[sbs];

        std::vector<std::vector<double>> times, par10;
        std::vector<double> sbsTime, oracleTime;
        for (std::size_t k : solvable)
        {
            const LabelledProblem &lp = dataset.problems[split.test[k]];
            std::vector<double> p10(planners);
            for (std::size_t p = 0; p < planners; ++p)
                p10[p] =
                    par10Seconds(lp.meanSeconds[p], lp.solvedRuns[p], lp.runs[p], dataset.timeoutSeconds);
            times.push_back(lp.meanSeconds);
            par10.push_back(p10);
            sbsTime.push_back(lp.meanSeconds[sbs]);
            oracleTime.push_back(*std::min_element(lp.meanSeconds.begin(), lp.meanSeconds.end()));
        }
        table.sbsSeconds = std::accumulate(sbsTime.begin(), sbsTime.end(), 0.0);
        table.oracleSeconds = std::accumulate(oracleTime.begin(), oracleTime.end(), 0.0);
        const auto resamples = bootstrapResamples(solvable.size(), options.bootstrapResamples, options.seed);

        // The noise ceiling: pick by the first half's means, score on the second half's.
        const bool halves =
            std::all_of(solvable.begin(), solvable.end(),
                        [&](std::size_t k)
                        { return dataset.problems[split.test[k]].secondHalfSeconds.size() == planners; });
        std::vector<double> ceilingGaps; // per resample, for the rows' fraction of the ceiling
        if (halves)
        {
            SplitMix64 ties = tieStream(options.seed, "table1", "noise ceiling");
            std::vector<double> sbs2, oracle2, chosen2;
            for (std::size_t k : solvable)
            {
                const LabelledProblem &lp = dataset.problems[split.test[k]];
                sbs2.push_back(lp.secondHalfSeconds[sbs]);
                oracle2.push_back(
                    *std::min_element(lp.secondHalfSeconds.begin(), lp.secondHalfSeconds.end()));
                chosen2.push_back(lp.secondHalfSeconds[argminRandomTies(lp.firstHalfSeconds, ties)]);
            }
            auto total = [](const std::vector<double> &v)
            { return std::accumulate(v.begin(), v.end(), 0.0); };
            table.noiseCeiling.value = nanIfNone(gapClosed(total(sbs2), total(oracle2), total(chosen2)));
            for (const auto &resample : resamples)
            {
                double s = 0.0, v = 0.0, c = 0.0;
                for (std::size_t j : resample)
                {
                    s += sbs2[j];
                    v += oracle2[j];
                    c += chosen2[j];
                }
                ceilingGaps.push_back(nanIfNone(gapClosed(s, v, c)));
            }
            table.noiseCeiling.interval = percentileInterval(ceilingGaps, options.confidence);
        }

        for (const MethodScores &m : methods)
        {
            checkCoverage(m, split.test.size(), planners);
            SplitMix64 ties = tieStream(options.seed, "table1", m.name);
            std::vector<std::size_t> picks;
            std::vector<double> chosen, overhead, hit;
            for (std::size_t j = 0; j < solvable.size(); ++j)
            {
                const std::size_t k = solvable[j];
                picks.push_back(argminRandomTies(m.scores[k], ties));
                chosen.push_back(times[j][picks.back()]);
                overhead.push_back(m.overheadSeconds[k]);
                hit.push_back(chosen.back() == oracleTime[j] ? 1.0 : 0.0);
            }
            const SelectionTotals totals = selectionTotals(picks, times, par10);
            SelectionRow row;
            row.method = m.name;
            row.kind = m.kind;
            row.task = m.task;
            row.totalSeconds = totals.totalSeconds;
            row.overheadSeconds = std::accumulate(overhead.begin(), overhead.end(), 0.0);
            row.totalWithOverheadSeconds = row.totalSeconds + row.overheadSeconds;
            row.par10Seconds = totals.par10Seconds;
            row.mcpSeconds = totals.mcpSeconds;
            row.gapClosed.value =
                nanIfNone(gapClosed(table.sbsSeconds, table.oracleSeconds, row.totalSeconds));
            row.gapClosedWithOverhead.value =
                nanIfNone(gapClosed(table.sbsSeconds, table.oracleSeconds, row.totalWithOverheadSeconds));
            row.accuracy.value = totals.accuracy;
            row.picks = picks;

            // A fraction of a ceiling at or below 0 (noise leaves nothing to close) means nothing.
            auto fraction = [](double gap, double ceiling)
            { return ceiling > 0.0 ? gap / ceiling : std::numeric_limits<double>::quiet_NaN(); };
            row.fractionOfCeiling.value = fraction(row.gapClosed.value, table.noiseCeiling.value);

            std::vector<double> gaps, gapsWithOverhead, accuracies, fractions;
            for (std::size_t b = 0; b < resamples.size(); ++b)
            {
                const auto &resample = resamples[b];
                double s = 0.0, v = 0.0, c = 0.0, o = 0.0, h = 0.0;
                for (std::size_t j : resample)
                {
                    s += sbsTime[j];
                    v += oracleTime[j];
                    c += chosen[j];
                    o += overhead[j];
                    h += hit[j];
                }
                gaps.push_back(nanIfNone(gapClosed(s, v, c)));
                gapsWithOverhead.push_back(nanIfNone(gapClosed(s, v, c + o)));
                accuracies.push_back(h / static_cast<double>(resample.size()));
                if (halves)
                    fractions.push_back(fraction(gaps.back(), ceilingGaps[b]));
            }
            if (halves)
                row.fractionOfCeiling.interval = percentileInterval(fractions, options.confidence);
            row.gapClosed.interval = percentileInterval(gaps, options.confidence);
            row.gapClosedWithOverhead.interval = percentileInterval(gapsWithOverhead, options.confidence);
            row.accuracy.interval = percentileInterval(accuracies, options.confidence);
            table.rows.push_back(row);
        }
        return table;
    }

    EasiestProblemTable easiestProblemTable(const RuntimeDataset &dataset,
                                            const std::vector<std::size_t> &test,
                                            const std::vector<MethodScores> &methods,
                                            const EvaluationOptions &options)
    {
        if (test.empty())
            throw Error("evaluation: no held-out problems for the easiest-problem table");
        if (options.table2MinProblems < 1 || options.table2MinProblems > options.table2MaxProblems)
            throw Error("evaluation: easiest-problem draws need 1 <= min <= max problems");
        EasiestProblemTable table;
        table.planners = dataset.planners;
        table.iterations = options.table2Iterations;
        table.maxProblems = std::min(options.table2MaxProblems, test.size());
        table.minProblems = std::min(options.table2MinProblems, table.maxProblems);
        std::vector<const MethodScores *> used;
        for (const MethodScores &m : methods)
        {
            checkCoverage(m, test.size(), dataset.planners.size());
            if (m.ranksProblems)
            {
                used.push_back(&m);
                table.methods.push_back(m.name);
            }
            else
                table.skipped.push_back(
                    m.name + ": " +
                    (m.table2Note.empty() ? "scores are not comparable across problems" : m.table2Note));
        }
        table.totals.assign(table.planners.size(), std::vector<double>(used.size(), 0.0));
        const bool halves =
            std::all_of(test.begin(), test.end(),
                        [&](std::size_t i)
                        { return dataset.problems.at(i).secondHalfSeconds.size() == table.planners.size(); });
        std::vector<std::size_t> positions(test.size());
        std::vector<double> candidates;
        for (std::size_t p = 0; p < table.planners.size(); ++p)
        {
            SplitMix64 ceilingTies = tieStream(options.seed, "table2/" + table.planners[p], "noise ceiling");
            double ceilingSeconds = 0.0, secondHalfBestSeconds = 0.0;
            std::iota(positions.begin(), positions.end(), 0);
            SplitMix64 draws = tieStream(options.seed, "table2/draws", table.planners[p]);
            std::vector<SplitMix64> ties;
            for (const MethodScores *m : used)
                ties.push_back(tieStream(options.seed, "table2/" + table.planners[p], m->name));
            const std::size_t span = table.maxProblems - table.minProblems + 1;
            for (std::size_t iteration = 0; iteration < table.iterations; ++iteration)
            {
                const std::size_t n = table.minProblems + static_cast<std::size_t>(draws.next() % span);
                // Partial Fisher-Yates: the first n positions become a uniform draw without replacement.
                for (std::size_t a = 0; a < n; ++a)
                {
                    const std::size_t b = a + static_cast<std::size_t>(draws.next() % (positions.size() - a));
                    std::swap(positions[a], positions[b]);
                }
                for (std::size_t m = 0; m < used.size(); ++m)
                {
                    candidates.clear();
                    for (std::size_t a = 0; a < n; ++a)
                        candidates.push_back(used[m]->scores[positions[a]][p]);
                    const std::size_t pick = positions[argminRandomTies(candidates, ties[m])];
                    table.totals[p][m] += dataset.problems.at(test[pick]).meanSeconds[p];
                }
                if (halves)
                {
                    candidates.clear();
                    double best = std::numeric_limits<double>::infinity();
                    for (std::size_t a = 0; a < n; ++a)
                    {
                        const LabelledProblem &lp = dataset.problems.at(test[positions[a]]);
                        candidates.push_back(lp.firstHalfSeconds[p]);
                        best = std::min(best, lp.secondHalfSeconds[p]);
                    }
                    const std::size_t pick = positions[argminRandomTies(candidates, ceilingTies)];
                    ceilingSeconds += dataset.problems.at(test[pick]).secondHalfSeconds[p];
                    secondHalfBestSeconds += best;
                }
            }
            if (halves)
                table.noiseCeilingRatio.push_back(secondHalfBestSeconds > 0.0
                                                      ? ceilingSeconds / secondHalfBestSeconds
                                                      : std::numeric_limits<double>::quiet_NaN());
        }
        return table;
    }

    TampTable tampTable(const RuntimeDataset &dataset, const std::vector<std::size_t> &test,
                        const std::vector<MethodScores> &methods, const EvaluationOptions &options)
    {
        const auto plannerIt =
            std::find(dataset.planners.begin(), dataset.planners.end(), options.table3Planner);
        if (plannerIt == dataset.planners.end())
            throw Error("evaluation: Table III planner '" + options.table3Planner +
                        "' is not in the dataset (planners: " + joined(dataset.planners) + ")");
        const auto planner = static_cast<std::size_t>(plannerIt - dataset.planners.begin());
        TampTable table;
        table.planner = options.table3Planner;
        table.heldOutProblems = test.size();
        std::vector<CellMove> moves;
        std::vector<std::size_t> positions; // move -> position in `test`
        std::vector<double> trueSeconds;
        for (std::size_t k = 0; k < test.size(); ++k)
        {
            const LabelledProblem &lp = dataset.problems.at(test[k]);
            std::optional<std::size_t> start, goal;
            // Table III's cells are nav2d workspace cells; other families' problems have none.
            const Nav2dProblem *nav2d = asNav2d(*lp.problem);
            if (!nav2d)
            {
                ++table.otherFamilies[lp.problem->family()];
                continue;
            }
            try
            {
                start = poseCell(nav2d->start);
                goal = poseCell(nav2d->goal);
            }
            catch (const Error &e)
            {
                throw Error("evaluation: problem '" + lp.problem->id() + "': " + e.what());
            }
            if (!start || !goal)
            {
                table.problemsWithoutCell.push_back(lp.problem->id());
                continue;
            }
            moves.push_back({*start, *goal});
            positions.push_back(k);
            trueSeconds.push_back(lp.meanSeconds[planner]);
        }
        std::vector<SequenceMethod> costed;
        for (const MethodScores &m : methods)
        {
            checkCoverage(m, test.size(), dataset.planners.size());
            if (!m.ranksProblems)
            {
                table.skipped.push_back(
                    m.name + ": " +
                    (m.table2Note.empty() ? "scores are not comparable across problems" : m.table2Note));
                continue;
            }
            SequenceMethod sm{m.name, {}};
            for (std::size_t k : positions)
            {
                const double score = m.scores[k][planner];
                sm.costs.push_back(m.task == "regress" ? std::exp(score) : score);
            }
            costed.push_back(std::move(sm));
        }
        const CellGraph graph(kPoseCells, std::move(moves));
        table.triples = sequenceTable(graph, trueSeconds, costed, 3, SequenceSearch::TripleEnumeration,
                                      options.table3Conditions, options.seed);
        for (std::size_t length : options.table3SequenceLengths)
        {
            table.shortestPaths.push_back(sequenceTable(graph, trueSeconds, costed, length,
                                                        SequenceSearch::ShortestPath,
                                                        options.table3Conditions, options.seed));
            if (length == 3)
                table.shortestPathMatchesTriples =
                    table.shortestPaths.back().conditions == table.triples.conditions &&
                    table.shortestPaths.back().picks == table.triples.picks;
        }
        return table;
    }

    std::vector<FamilySelection> selectionByFamily(const EvaluationReport &report)
    {
        const SelectionTable &t = report.table1;
        const std::vector<std::string> &planners = report.table2.planners;
        const auto sbsIt = std::find(planners.begin(), planners.end(), t.sbsPlanner);
        if (sbsIt == planners.end())
            throw Error("evaluation: SBS planner '" + t.sbsPlanner + "' is not an evaluated planner");
        const auto sbs = static_cast<std::size_t>(sbsIt - planners.begin());
        std::map<std::string, FamilySelection> byFamily;
        for (std::size_t j = 0; j < t.solvable.size(); ++j)
        {
            const LabelledProblem &lp = report.heldOut.at(t.solvable[j]);
            const std::string family = sceneFamilyOfLine(lp.problem->toJsonLine());
            FamilySelection &f = byFamily[family];
            if (f.totalSeconds.empty())
            {
                f.family = family.empty() ? "(no scene family)" : family;
                f.totalSeconds.assign(t.rows.size(), 0.0);
            }
            ++f.problems;
            f.solvable.push_back(j);
            f.sbsSeconds += lp.meanSeconds.at(sbs);
            f.oracleSeconds += *std::min_element(lp.meanSeconds.begin(), lp.meanSeconds.end());
            for (std::size_t r = 0; r < t.rows.size(); ++r)
                f.totalSeconds[r] += lp.meanSeconds.at(t.rows[r].picks.at(j));
        }
        std::vector<FamilySelection> families;
        if (byFamily.size() < 2)
            return families;
        for (auto &[name, f] : byFamily)
        {
            const double gap = f.sbsSeconds - f.oracleSeconds;
            for (double total : f.totalSeconds)
                f.gapClosed.push_back(gap > 0.0 ? (f.sbsSeconds - total) / gap
                                                : std::numeric_limits<double>::quiet_NaN());
            families.push_back(std::move(f));
        }
        return families;
    }

    EvaluationReport evaluatePortfolio(const RuntimeDataset &dataset, const DatasetSplit &split,
                                       std::vector<MethodScores> methods, EvaluationSetup setup,
                                       const EvaluationOptions &options)
    {
        std::set<std::string> names;
        for (const MethodScores &m : methods)
            if (!names.insert(m.name).second)
                throw Error("evaluation: two methods are named '" + m.name + "'");
        EvaluationReport report;
        report.table1 = selectionTable(dataset, split, methods, options);
        report.table2 = easiestProblemTable(dataset, split.test, methods, options);
        report.table3 = tampTable(dataset, split.test, methods, options);
        report.setup = std::move(setup);
        report.options = options;
        report.methods = std::move(methods);
        for (std::size_t i : split.test)
            report.heldOut.push_back(dataset.problems.at(i));
        return report;
    }

    namespace
    {
        nlohmann::ordered_json number(double v)
        {
            return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
        }

        nlohmann::ordered_json interval(const Interval &i)
        {
            return nlohmann::ordered_json::array({number(i.low), number(i.high)});
        }

        /// Index of the oracle among a table's methods, if it is there.
        std::optional<std::size_t> oracleColumn(const EvaluationReport &report,
                                                const std::vector<std::string> &tableMethods)
        {
            for (std::size_t m = 0; m < tableMethods.size(); ++m)
                for (const MethodScores &method : report.methods)
                    if (method.name == tableMethods[m] && method.kind == "oracle")
                        return m;
            return std::nullopt;
        }

        double ratio(double a, double b)
        {
            return b > 0 ? a / b : std::numeric_limits<double>::quiet_NaN();
        }

        double medianOverheadMs(const EvaluationReport &report, const std::string &name)
        {
            for (const MethodScores &m : report.methods)
                if (m.name == name)
                    return 1e3 * median(m.overheadSeconds);
            return std::numeric_limits<double>::quiet_NaN();
        }

        std::string withInterval(const Estimate &e, int digits)
        {
            if (!std::isfinite(e.value))
                return "n/a";
            return fixed(e.value, digits) + " [" + fixed(e.interval.low, digits) + ", " +
                   fixed(e.interval.high, digits) + "]";
        }

        const char *searchName(SequenceSearch search)
        {
            return search == SequenceSearch::TripleEnumeration ? "triple enumeration" : "shortest path";
        }

        /// Min, median and max number of candidate sequences over a table's conditions (0 if none).
        std::vector<double> candidateSpread(const SequenceTable &t)
        {
            std::vector<double> counts(t.candidates.begin(), t.candidates.end());
            if (counts.empty())
                return {0.0, 0.0, 0.0};
            return {*std::min_element(counts.begin(), counts.end()), median(counts),
                    *std::max_element(counts.begin(), counts.end())};
        }

        double sequenceRatioToOracle(const EvaluationReport &report, const SequenceTable &t, std::size_t m)
        {
            const auto oracle = oracleColumn(report, t.methods);
            return oracle ? ratio(t.totalSeconds[m], t.totalSeconds[*oracle])
                          : std::numeric_limits<double>::quiet_NaN();
        }

        nlohmann::ordered_json sequenceMethodsJson(const EvaluationReport &report, const SequenceTable &t)
        {
            nlohmann::ordered_json methods = nlohmann::ordered_json::object();
            for (std::size_t m = 0; m < t.methods.size(); ++m)
                methods[t.methods[m]] = {{"total_s", t.totalSeconds[m]},
                                         {"ratio_to_oracle", number(sequenceRatioToOracle(report, t, m))},
                                         {"picks_with_repeated_problem", t.picksWithRepeatedMove[m]}};
            return methods;
        }

        nlohmann::ordered_json sequenceSetupJson(const SequenceTable &t)
        {
            const std::vector<double> spread = candidateSpread(t);
            return {
                {"length", t.length},
                {"search", searchName(t.search)},
                {"possible_conditions", t.possibleConditions},
                {"feasible_conditions", t.feasibleConditions},
                {"conditions", t.conditions.size()},
                {"candidates_per_condition", {{"min", spread[0]}, {"median", spread[1]}, {"max", spread[2]}}},
                {"problems_on_no_sequence", t.movesOnNoSequence}};
        }
    } // namespace

    std::string evaluationJson(const EvaluationReport &report)
    {
        const EvaluationSetup &s = report.setup;
        const EvaluationOptions &o = report.options;
        const SelectionTable &t1 = report.table1;
        nlohmann::ordered_json j;
        j["format"] = "ompl_portfolio.evaluation/1";
        j["command"] = s.command;
        j["database"] = s.database;
        j["data_fingerprint"] = s.dataFingerprint;
        j["planners"] = s.planners;
        j["timeout_s"] = s.timeoutSeconds;
        j["seed"] = o.seed;
        j["split"] = {{"seed", s.splitSeed},
                      {"test_fraction", s.testFraction},
                      {"validation_fraction", s.validationFraction},
                      {"train", s.trainProblems},
                      {"validation", s.validationProblems},
                      {"test", s.testProblems}};
        j["bootstrap"] = {{"resamples", o.bootstrapResamples},
                          {"confidence", o.confidence},
                          {"method", "percentile"},
                          {"seed", o.seed}};
        j["overhead_timing"] = {{"repetitions", s.timingRepetitions},
                                {"statistic", "median wall time of predict() per problem"}};
        j["methods"] = nlohmann::ordered_json::array();
        for (const MethodScores &m : report.methods)
            j["methods"].push_back(
                {{"name", m.name}, {"kind", m.kind}, {"task", m.task}, {"source", m.source}});
        j["sbs"] = {{"planner", t1.sbsPlanner}, {"chosen_on", "train"}, {"total_s", t1.sbsSeconds}};
        j["oracle_total_s"] = t1.oracleSeconds;
        j["noise_ceiling"] = {{"gap_closed", number(t1.noiseCeiling.value)},
                              {"gap_closed_ci", interval(t1.noiseCeiling.interval)},
                              {"rule",
                               "oracle picking by the first half of each planner's runs, scored with the "
                               "SBS and the oracle on the second half"}};
        j["sbs_oracle_ratio"] = number(ratio(t1.sbsSeconds, t1.oracleSeconds));
        j["solvable_test_problems"] = t1.solvableProblems;
        j["unsolved"] = {{"count", t1.unsolved.size()},
                         {"ids", t1.unsolved},
                         {"note", "held-out problems no planner solved in any run: excluded from table1, "
                                  "included in table2"}};
        nlohmann::ordered_json table1 = nlohmann::ordered_json::object();
        for (const SelectionRow &r : t1.rows)
        {
            nlohmann::ordered_json row;
            row["kind"] = r.kind;
            row["task"] = r.task;
            row["total_s"] = r.totalSeconds;
            row["overhead_s"] = r.overheadSeconds;
            row["overhead_median_ms"] = number(medianOverheadMs(report, r.method));
            row["total_with_overhead_s"] = r.totalWithOverheadSeconds;
            row["gap_closed"] = number(r.gapClosed.value);
            row["gap_closed_ci"] = interval(r.gapClosed.interval);
            row["gap_closed_with_overhead"] = number(r.gapClosedWithOverhead.value);
            row["gap_closed_with_overhead_ci"] = interval(r.gapClosedWithOverhead.interval);
            row["fraction_of_ceiling"] = number(r.fractionOfCeiling.value);
            row["fraction_of_ceiling_ci"] = interval(r.fractionOfCeiling.interval);
            row["par10"] = r.par10Seconds;
            row["mcp"] = r.mcpSeconds;
            row["accuracy"] = r.accuracy.value;
            row["accuracy_ci"] = interval(r.accuracy.interval);
            table1[r.method] = row;
        }
        j["table1"] = table1;
        if (const std::vector<FamilySelection> families = selectionByFamily(report); !families.empty())
        {
            nlohmann::ordered_json byFamily = nlohmann::ordered_json::object();
            for (const FamilySelection &f : families)
            {
                nlohmann::ordered_json methods = nlohmann::ordered_json::object();
                for (std::size_t r = 0; r < t1.rows.size(); ++r)
                    methods[t1.rows[r].method] = {{"total_s", f.totalSeconds[r]},
                                                  {"gap_closed", number(f.gapClosed[r])}};
                byFamily[f.family] = {{"problems", f.problems},
                                      {"sbs_s", f.sbsSeconds},
                                      {"oracle_s", f.oracleSeconds},
                                      {"methods", methods}};
            }
            j["table1_by_scene_family"] = byFamily;
        }
        const EasiestProblemTable &t2 = report.table2;
        const auto oracle = oracleColumn(report, report.table2.methods);
        nlohmann::ordered_json table2 = nlohmann::ordered_json::object();
        for (std::size_t p = 0; p < t2.planners.size(); ++p)
        {
            nlohmann::ordered_json column = nlohmann::ordered_json::object();
            for (std::size_t m = 0; m < t2.methods.size(); ++m)
                column[t2.methods[m]] = {
                    {"total_s", t2.totals[p][m]},
                    {"ratio_to_oracle", number(oracle ? ratio(t2.totals[p][m], t2.totals[p][*oracle])
                                                      : std::numeric_limits<double>::quiet_NaN())}};
            table2[t2.planners[p]] = column;
        }
        j["table2"] = table2;
        j["table2_setup"] = {{"iterations", t2.iterations},
                             {"min_problems", t2.minProblems},
                             {"max_problems", t2.maxProblems},
                             {"skipped", t2.skipped}};
        nlohmann::ordered_json ceiling2 = nullptr;
        if (!t2.noiseCeilingRatio.empty())
        {
            ceiling2 = nlohmann::ordered_json::object();
            for (std::size_t p = 0; p < t2.planners.size(); ++p)
                ceiling2[t2.planners[p]] = number(t2.noiseCeilingRatio[p]);
        }
        j["table2_noise_ceiling"] = ceiling2;
        const TampTable &t3 = report.table3;
        j["table3"] = sequenceMethodsJson(report, t3.triples);
        nlohmann::ordered_json setup3 = sequenceSetupJson(t3.triples);
        setup3["planner"] = t3.planner;
        setup3["held_out_problems"] = t3.heldOutProblems;
        setup3["problems_without_cell"] = {{"count", t3.problemsWithoutCell.size()},
                                           {"ids", t3.problemsWithoutCell}};
        setup3["problems_of_other_families"] = t3.otherFamilies;
        setup3["cells"] = {
            {"x_segments", kXSegments},
            {"x_segment_width", 0.1},
            {"x_range", {0.0, 0.1 * kXSegments}},
            {"x_rule", "segment k = [k/10, (k+1)/10), the last includes 0.9; x outside: no cell"},
            {"theta_quadrants", kThetaQuadrants},
            {"theta_rule", "theta normalised to [0, 2pi); quadrant q = [q pi/2, (q+1) pi/2)"},
            {"y", "ignored"}};
        setup3["cost"] =
            "sum of predicted times: exp(score) for regressors, the score otherwise (true time for "
            "the oracle, obstacle count, random number); ties broken at random";
        setup3["skipped"] = t3.skipped;
        j["table3_setup"] = setup3;
        nlohmann::ordered_json sequences = nlohmann::ordered_json::object();
        for (const SequenceTable &t : t3.shortestPaths)
        {
            nlohmann::ordered_json entry = sequenceSetupJson(t);
            entry["methods"] = sequenceMethodsJson(report, t);
            if (t.length == 3 && t3.shortestPathMatchesTriples)
                entry["matches_table3"] = *t3.shortestPathMatchesTriples;
            sequences[std::to_string(t.length)] = entry;
        }
        j["sequences"] = sequences;
        if (report.execution)
        {
            j["execution"] = executionJson(*report.execution);
            j["execution_setup"] = executionSetupJson(*report.execution);
        }
        if (!report.symmetry.empty())
        {
            nlohmann::ordered_json symmetry = nlohmann::ordered_json::object();
            for (const MirrorSymmetry &r : report.symmetry)
            {
                nlohmann::ordered_json spread = nlohmann::ordered_json::object();
                for (std::size_t p = 0; p < r.meanSpread.size() && p < s.planners.size(); ++p)
                    spread[s.planners[p]] = {{"mean", number(r.meanSpread[p])},
                                             {"median", number(r.medianSpread[p])}};
                symmetry[r.method] = {
                    {"source", r.source},
                    {"score", r.predictsTime ? "log seconds" : "-log P(fastest)"},
                    {"problems", r.problems},
                    {"choice_changed", r.choiceChanged},
                    {"choice_changed_fraction", number(r.choiceChangedFraction())},
                    {"largest_spread",
                     {{"mean", number(r.meanLargestSpread)}, {"median", number(r.medianLargestSpread)}}},
                    {"spread", spread}};
            }
            j["symmetry"] = symmetry;
            j["symmetry_setup"] = {
                {"images", {"x", "y", "xy"}},
                {"mirror", "about the workspace centre: x -> xMin + xMax - x (theta -> pi - theta), "
                           "y -> yMin + yMax - y (theta -> -theta), both (theta -> theta + pi); start, goal "
                           "and obstacles"},
                {"choice_changed", "problems whose lowest-score planner differs between the problem and "
                                   "at least one image"},
                {"spread", "per problem and planner, max - min of the score over the four images; mean "
                           "and median over the problems (largest_spread: of each problem's largest "
                           "spread over the planners)"}};
        }
        j["notes"] = s.notes;
        return j.dump(2);
    }

    namespace
    {
        /// The Table III section of the Markdown report.
        std::string tampMarkdown(const EvaluationReport &report)
        {
            const TampTable &t3 = report.table3;
            std::vector<const SequenceTable *> tables{&t3.triples};
            for (const SequenceTable &t : t3.shortestPaths)
                tables.push_back(&t);
            std::size_t ofOtherFamilies = 0;
            std::vector<std::string> families;
            for (const auto &[family, count] : t3.otherFamilies)
            {
                ofOtherFamilies += count;
                families.push_back(family + " " + std::to_string(count));
            }
            std::ostringstream md;
            md << "\n## Table III: task-and-motion planning sequences (" << t3.planner << ", "
               << report.options.table3Conditions << " random initial conditions)\n\n";
            // The paper's sequences are moves between nav2d cells; an all-arm split has none.
            if (ofOtherFamilies == t3.heldOutProblems)
            {
                md << "Not applicable: a sequence is a chain of moves between nav2d workspace cells, and "
                      "none of the "
                   << t3.heldOutProblems << " held-out problems is a nav2d problem (" << joined(families)
                   << ").\n";
                return md.str();
            }
            md << "Each held-out problem is a move between cells: a cell is an x segment of 0.1 in [0, 0.9] "
                  "(the last includes 0.9) and a quadrant of theta normalised to [0, 2 pi); y is ignored. An "
                  "initial condition fixes the first element's start cell and the last element's goal cell, "
                  "and "
                  "each element must start in the cell where the previous one ends (a problem may be used "
                  "again). For random feasible initial conditions, the same for every method, each method "
                  "picks "
                  "the sequence with the lowest sum of predicted times (exp of a regressor's predicted log "
                  "time; "
                  "obstacle counts for least obstacles; ties at random) and is charged the sum of the chosen "
                  "problems' true mean "
               << t3.planner
               << " times. Triples are enumerated as in the paper; the shortest-path search (dynamic "
                  "programming over elements still to go and cell) plans sequences of any length and, for "
                  "length 3, made the same picks as the enumeration: "
               << (t3.shortestPathMatchesTriples ? (*t3.shortestPathMatchesTriples ? "yes" : "**no**")
                                                 : "not checked")
               << ".\n\n";
            md << "| method | triples (enumerated) s |";
            for (const SequenceTable &t : t3.shortestPaths)
                md << " length " << t.length << " (shortest path) s |";
            md << "\n|---|";
            for (std::size_t c = 0; c < tables.size(); ++c)
                md << "---:|";
            md << "\n";
            for (std::size_t m = 0; m < t3.triples.methods.size(); ++m)
            {
                md << "| " << t3.triples.methods[m] << " |";
                for (const SequenceTable *t : tables)
                    md << " " << fixed(t->totalSeconds[m], 3) << " ("
                       << fixed(sequenceRatioToOracle(report, *t, m), 2) << ") |";
                md << "\n";
            }
            md << "\nTotals in seconds over the conditions, ratio to the oracle in parentheses.\n\n";
            md << "| sequences | feasible conditions | conditions used | candidates per condition (min / "
                  "median / max) | problems on no sequence | picks repeating a problem |\n";
            md << "|---|---:|---:|---|---:|---|\n";
            for (const SequenceTable *t : tables)
            {
                const std::vector<double> spread = candidateSpread(*t);
                std::vector<std::string> repeats;
                for (std::size_t m = 0; m < t->methods.size(); ++m)
                    repeats.push_back(t->methods[m] + " " + std::to_string(t->picksWithRepeatedMove[m]));
                md << "| length " << t->length << ", " << searchName(t->search) << " | "
                   << t->feasibleConditions << " of " << t->possibleConditions << " | "
                   << t->conditions.size() << " | " << fixed(spread[0], 0) << " / " << fixed(spread[1], 1)
                   << " / " << fixed(spread[2], 0) << " | " << t->movesOnNoSequence << " | "
                   << joined(repeats) << " |\n";
            }
            md << "\nHeld-out problems: " << t3.heldOutProblems << "; with a start or goal pose in no cell "
               << "(x outside [0, 0.9]), left out: " << t3.problemsWithoutCell.size()
               << (t3.problemsWithoutCell.empty() ? "" : " (" + joined(t3.problemsWithoutCell) + ")")
               << (families.empty() ? std::string()
                                    : "; of families without cells, left out: " + joined(families))
               << ".\n";
            if (!t3.skipped.empty())
            {
                md << "\nNot in Table III:\n\n";
                for (const std::string &skip : t3.skipped)
                    md << "- " << skip << "\n";
            }
            return md.str();
        }
    } // namespace

    std::string evaluationMarkdown(const EvaluationReport &report)
    {
        const EvaluationSetup &s = report.setup;
        const EvaluationOptions &o = report.options;
        const SelectionTable &t1 = report.table1;
        const EasiestProblemTable &t2 = report.table2;
        std::ostringstream md;
        md << "# Portfolio evaluation (Tables I-III)\n\n";
        md << "Regenerate with:\n\n```\n" << s.command << "\n```\n\n";
        md << "## Data and seeds\n\n";
        md << "- Database: `" << s.database << "` (fingerprint " << s.dataFingerprint << "), planners "
           << joined(s.planners) << ", timeout " << fixed(s.timeoutSeconds, 2) << " s.\n";
        md << "- Split by problem, seed " << s.splitSeed << " (test fraction " << fixed(s.testFraction, 2)
           << ", validation fraction " << fixed(s.validationFraction, 2) << "): " << s.trainProblems
           << " train, " << s.validationProblems << " validation, " << s.testProblems
           << " held-out (test).\n";
        md << "- Evaluation seed " << o.seed << " (bootstrap, random baseline, tie-breaks, Table II draws); "
           << o.bootstrapResamples << " bootstrap resamples over problems, " << fixed(100 * o.confidence, 0)
           << "% percentile intervals.\n";
        md << "- Unsolved by every planner in every run: " << t1.unsolved.size() << " of " << s.testProblems
           << " held-out problems" << (t1.unsolved.empty() ? "" : " (" + joined(t1.unsolved) + ")")
           << "; excluded from Table I (each would add the same " << fixed(s.timeoutSeconds, 2)
           << " s to every method's total), kept in Table II.\n";
        md << "- SBS (lowest total on the training split): " << t1.sbsPlanner << ". On the "
           << t1.solvableProblems << " solvable held-out problems SBS " << fixed(t1.sbsSeconds, 3)
           << " s, oracle " << fixed(t1.oracleSeconds, 3) << " s, SBS/oracle ratio "
           << fixed(ratio(t1.sbsSeconds, t1.oracleSeconds), 3) << ".\n";
        md << "- Noise ceiling (an oracle picking by the first half of each planner's runs, scored on the "
              "second half): gap closed "
           << withInterval(t1.noiseCeiling, 3)
           << ". No selector can expect to close more with labels this noisy; \"of ceiling\" below is a "
              "method's gap closed divided by it.\n\n";
        md << "## Table I: per-problem planner selection (held-out split)\n\n";
        md << "| method | kind | task | total s | overhead s | total + overhead s | median overhead ms | gap "
              "closed [95% CI] | of ceiling [95% CI] | gap closed incl. overhead [95% CI] | PAR10 s | MCP s "
              "| "
              "accuracy [95% CI] |\n";
        md << "|---|---|---|---:|---:|---:|---:|---|---|---|---:|---:|---|\n";
        for (const SelectionRow &r : t1.rows)
            md << "| " << r.method << " | " << r.kind << " | " << (r.task.empty() ? "-" : r.task) << " | "
               << fixed(r.totalSeconds, 3) << " | " << fixed(r.overheadSeconds, 3) << " | "
               << fixed(r.totalWithOverheadSeconds, 3) << " | "
               << fixed(medianOverheadMs(report, r.method), 3) << " | " << withInterval(r.gapClosed, 3)
               << " | " << withInterval(r.fractionOfCeiling, 3) << " | "
               << withInterval(r.gapClosedWithOverhead, 3) << " | " << fixed(r.par10Seconds, 4) << " | "
               << fixed(r.mcpSeconds, 4) << " | " << withInterval(r.accuracy, 3) << " |\n";
        md << "\nTotals are sums of the chosen planner's true mean time (unsolved runs counted as the "
              "timeout) "
              "over the solvable held-out problems. Overhead: the selector's own time per problem, the "
              "median "
              "wall time of "
           << s.timingRepetitions
           << " `predict()` calls on the problem's scene (graph or grid construction and the network), "
              "summed; "
              "the oracle has none. Gap closed = (SBS - method) / (SBS - oracle), computed directly. PAR10: "
              "mean "
              "expected time with each unsolved run counted as 10 x timeout. MCP: mean (chosen - best) time. "
              "Accuracy: fraction of problems whose choice is a fastest planner. Ties in a method's scores "
              "are "
              "broken at random (seeded): least obstacles has no opinion on planners, so in Table I it is a "
              "second random selector.\n\n";
        if (const std::vector<FamilySelection> families = selectionByFamily(report); !families.empty())
        {
            md << "## Table I by scene family\n\nGap closed on each scene family's solvable held-out "
                  "problems, "
                  "against the same SBS ("
               << t1.sbsPlanner
               << ") and the family's oracle (\"-\": the SBS is fastest on every problem of the family); "
                  "the last column is Table I's.\n\n| method |";
            for (const FamilySelection &f : families)
                md << " " << f.family << " |";
            md << " all |\n|---|";
            for (std::size_t c = 0; c <= families.size(); ++c)
                md << "---:|";
            md << "\n| problems |";
            for (const FamilySelection &f : families)
                md << " " << f.problems << " |";
            md << " " << t1.solvableProblems << " |\n| SBS / oracle s |";
            for (const FamilySelection &f : families)
                md << " " << fixed(f.sbsSeconds, 3) << " / " << fixed(f.oracleSeconds, 3) << " |";
            md << " " << fixed(t1.sbsSeconds, 3) << " / " << fixed(t1.oracleSeconds, 3) << " |\n";
            for (std::size_t r = 0; r < t1.rows.size(); ++r)
            {
                if (t1.rows[r].kind == "oracle" || t1.rows[r].kind == "sbs")
                    continue; // 1 and 0 by definition
                md << "| " << t1.rows[r].method << " |";
                for (const FamilySelection &f : families)
                    md << " " << (std::isnan(f.gapClosed[r]) ? std::string("-") : fixed(f.gapClosed[r], 3))
                       << " |";
                md << " " << fixed(t1.rows[r].gapClosed.value, 3) << " |\n";
            }
            md << "\n";
        }
        md << "## Table II: easiest-problem selection, " << t2.iterations << " iterations of "
           << t2.minProblems << "-" << t2.maxProblems << " random held-out problems\n\n";
        md << "Sum over iterations of the true mean time of the problem each method predicts easiest for the "
              "planner (ratio to the oracle in parentheses).\n\n";
        md << "| method |";
        for (const std::string &p : t2.planners)
            md << " " << p << " |";
        md << "\n|---|";
        for (std::size_t p = 0; p < t2.planners.size(); ++p)
            md << "---:|";
        md << "\n";
        const auto oracle = oracleColumn(report, report.table2.methods);
        for (std::size_t m = 0; m < t2.methods.size(); ++m)
        {
            md << "| " << t2.methods[m] << " |";
            for (std::size_t p = 0; p < t2.planners.size(); ++p)
            {
                md << " " << fixed(t2.totals[p][m], 2);
                if (oracle)
                    md << " (" << fixed(ratio(t2.totals[p][m], t2.totals[p][*oracle]), 2) << ")";
                md << " |";
            }
            md << "\n";
        }
        if (!t2.noiseCeilingRatio.empty())
        {
            md << "| *noise ceiling (ratio to the oracle)* |";
            for (std::size_t p = 0; p < t2.planners.size(); ++p)
                md << " (" << fixed(t2.noiseCeilingRatio[p], 2) << ") |";
            md << "\n\nNoise ceiling: on the same draws, the problem with the lowest mean over the first "
                  "half "
                  "of the planner's runs, scored on the second half, over the lowest second-half mean: the "
                  "best "
                  "ratio a selector can expect with labels this noisy.\n";
        }
        if (!t2.skipped.empty())
        {
            md << "\nNot in Table II:\n\n";
            for (const std::string &skip : t2.skipped)
                md << "- " << skip << "\n";
        }
        md << tampMarkdown(report);
        if (!report.symmetry.empty())
            md << "\n" << mirrorSymmetryMarkdown(report.symmetry, s.planners);
        if (report.execution)
            md << "\n" << executionMarkdown(*report.execution);
        md << "\n## Plots\n\n";
        for (const EvaluationPlot &plot : evaluationPlots(report))
            md << "![" << plot.file << "](" << plot.file << ")\n\n" << plot.caption << "\n\n";
        md << "## Models\n\n";
        for (const MethodScores &m : report.methods)
            if (!m.source.empty())
                md << "- " << m.name << ": `" << m.source << "` (" << m.kind << ", " << m.task << ")\n";
        if (!s.notes.empty())
        {
            md << "\n## Notes\n\n";
            for (const std::string &note : s.notes)
                md << "- " << note << "\n";
        }
        if (!report.execution)
            md << "\nNot yet reported: real execution (portfolio, children, parallel race: --execution).\n";
        return md.str();
    }
} // namespace ompl_portfolio

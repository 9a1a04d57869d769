// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/eval/EvaluationPlots.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Svg.h"
#include "ompl_portfolio/eval/SvgPlot.h"
#include "ompl_portfolio/scene/SceneSvg.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

namespace ompl_portfolio
{
    namespace
    {
        std::string seconds(double value)
        {
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%.3g", value);
            return buffer;
        }

        const std::vector<std::string> &plannersOf(const EvaluationReport &report)
        {
            return report.table2.planners;
        }

        const LabelledProblem &solvableProblem(const EvaluationReport &report, std::size_t j)
        {
            return report.heldOut.at(report.table1.solvable.at(j));
        }

        double bestTime(const LabelledProblem &lp)
        {
            return *std::min_element(lp.meanSeconds.begin(), lp.meanSeconds.end());
        }

        void requireConsistent(const EvaluationReport &report)
        {
            const SelectionTable &t = report.table1;
            if (report.heldOut.size() != report.setup.testProblems && report.setup.testProblems != 0)
                throw Error("evaluation plots: the report holds " + std::to_string(report.heldOut.size()) +
                            " held-out problems, its setup says " +
                            std::to_string(report.setup.testProblems));
            for (std::size_t k : t.solvable)
                if (k >= report.heldOut.size())
                    throw Error("evaluation plots: solvable problem " + std::to_string(k) +
                                " is not held out");
            for (const SelectionRow &r : t.rows)
                if (r.picks.size() != t.solvable.size())
                    throw Error("evaluation plots: method '" + r.method + "' has " +
                                std::to_string(r.picks.size()) + " picks for " +
                                std::to_string(t.solvable.size()) + " problems");
            if (t.rows.size() != report.methods.size())
                throw Error("evaluation plots: " + std::to_string(t.rows.size()) + " Table I rows for " +
                            std::to_string(report.methods.size()) + " methods");
        }

        EvaluationPlot predictedVsTrue(const EvaluationReport &report, std::size_t m, const std::string &file)
        {
            const MethodScores &method = report.methods[m];
            const std::vector<std::string> &planners = plannersOf(report);
            std::vector<std::vector<double>> truth(planners.size()), predicted(planners.size());
            double low = INFINITY, high = 0.0;
            for (std::size_t k = 0; k < report.heldOut.size(); ++k)
                for (std::size_t p = 0; p < planners.size(); ++p)
                {
                    truth[p].push_back(report.heldOut[k].meanSeconds.at(p));
                    predicted[p].push_back(std::exp(method.scores.at(k).at(p)));
                    low = std::min({low, truth[p].back(), predicted[p].back()});
                    high = std::max({high, truth[p].back(), predicted[p].back()});
                }
            // One range for both axes, so the diagonal is at 45 degrees.
            const double decadeLow = std::pow(10.0, std::floor(std::log10(low))),
                         decadeHigh = std::pow(10.0, std::ceil(std::log10(high)));
            PlotAxis x{"true mean time (s)", true, decadeLow, decadeHigh};
            PlotAxis y{"predicted time (s)", true, decadeLow, decadeHigh};
            SvgPlot plot(method.name + ": predicted vs true, " + std::to_string(report.heldOut.size()) +
                             " held-out problems",
                         x, y);
            plot.addDiagonal();
            for (std::size_t p = 0; p < planners.size(); ++p)
                plot.addScatter(planners[p], truth[p], predicted[p], categoricalColour(p));
            return {file,
                    method.name +
                        ": predicted against true mean time per held-out problem and planner (log-log; "
                        "never-solved runs count as the timeout; dashed: exact prediction).",
                    plot.svg(640.0, 560.0)};
        }

        EvaluationPlot cumulativeRuntime(const EvaluationReport &report)
        {
            const SelectionTable &t = report.table1;
            // Linear y up to 1.25 x the largest total of the methods other than random and least
            // obstacles: those differ by seconds at the end, which a range set by the random
            // baseline's total would flatten. Curves above it leave the plot; the legend gives
            // every total.
            double top = 0.0, all = 0.0;
            for (const SelectionRow &r : t.rows)
            {
                all = std::max(all, r.totalSeconds);
                if (r.kind != "random" && r.kind != "least-obstacles")
                    top = std::max(top, 1.25 * r.totalSeconds);
            }
            if (!(top > 0.0))
                top = all > 0.0 ? all : 1.0;
            SvgPlot plot("Cumulative runtime of each method's picks, " + std::to_string(t.solvable.size()) +
                             " solvable held-out problems",
                         PlotAxis{"problems, sorted by the true mean time of the method's pick", false, 0.0,
                                  static_cast<double>(t.solvable.size())},
                         PlotAxis{"cumulative true mean time (s)", false, 0.0, top});
            for (std::size_t r = 0; r < t.rows.size(); ++r)
            {
                std::vector<double> times;
                for (std::size_t j = 0; j < t.solvable.size(); ++j)
                    times.push_back(solvableProblem(report, j).meanSeconds.at(t.rows[r].picks[j]));
                std::sort(times.begin(), times.end());
                // Steps: over (j - 1, j] the total after the j-th problem.
                std::vector<double> x{0.0}, y;
                double total = 0.0;
                for (std::size_t j = 0; j < times.size(); ++j)
                {
                    total += times[j];
                    x.push_back(static_cast<double>(j + 1));
                    y.push_back(total);
                }
                y.push_back(total);
                plot.addLine(t.rows[r].method + " (" + seconds(total) + " s)", x, y, categoricalColour(r),
                             SvgPlot::LineShape::Steps);
            }
            return {
                "cumulative_runtime.svg",
                "Cumulative runtime: for each Table I method, the solvable held-out problems sorted by the "
                "true mean time of its pick (x) against the running total of those times (y; random and "
                "least "
                "obstacles leave the plot); a curve ends at the method's Table I total (in the legend), "
                "lower "
                "is better.",
                plot.svg(800.0, 520.0)};
        }

        EvaluationPlot winners(const EvaluationReport &report)
        {
            const SelectionTable &t = report.table1;
            const std::vector<std::string> &planners = plannersOf(report);
            SvgPlot plot("Fastest planner and each method's picks, " + std::to_string(t.solvable.size()) +
                             " solvable held-out problems",
                         PlotAxis{"planner", false, std::nullopt, std::nullopt},
                         PlotAxis{"problems", false, std::nullopt, std::nullopt});
            plot.setCategories(planners);
            std::vector<double> fastest(planners.size(), 0.0);
            for (std::size_t j = 0; j < t.solvable.size(); ++j)
                fastest[solvableProblem(report, j).fastest()] += 1.0;
            plot.addBars("fastest (labels)", fastest, "#333333");
            for (std::size_t r = 0; r < t.rows.size(); ++r)
            {
                if (t.rows[r].kind == "oracle")
                    continue; // its picks are the fastest planners
                std::vector<double> counts(planners.size(), 0.0);
                for (std::size_t pick : t.rows[r].picks)
                    counts.at(pick) += 1.0;
                plot.addBars(t.rows[r].method + " picks", counts, categoricalColour(r));
            }
            return {"winners.svg",
                    "Winners: how often each planner has the best true mean time on the solvable held-out "
                    "problems (dark), and how often each method picks it.",
                    plot.svg(820.0, 440.0)};
        }

        /// `chosen` drawn from above, two per row, each with its true times and every method's
        /// pick (row `row`'s in bold).
        EvaluationPlot problemDrawings(const EvaluationReport &report, std::size_t row,
                                       const std::vector<IllustrativeProblem> &chosen,
                                       const std::string &title, EvaluationPlot plot)
        {
            const SelectionTable &t = report.table1;
            const std::vector<std::string> &planners = plannersOf(report);
            std::vector<std::size_t> shownRows;
            for (std::size_t r = 0; r < t.rows.size(); ++r)
                if (t.rows[r].kind != "oracle")
                    shownRows.push_back(r);
            const double panelWidth = 440.0, sceneHeight = 300.0, lineHeight = 14.0;
            // The true times, a few planners per line so a large portfolio stays inside its panel.
            const std::size_t perLine = 3, truthLines = (planners.size() + perLine - 1) / perLine;
            const double panelHeight =
                40.0 + sceneHeight + lineHeight * (2.0 + truthLines + shownRows.size()) + 16.0;
            const std::size_t columns = 2, panels = std::max<std::size_t>(chosen.size(), 1);
            const std::size_t panelRows = (panels + columns - 1) / columns;
            SvgWriter svg(panelWidth * columns, 36.0 + panelHeight * panelRows);
            svg.text(panelWidth * columns / 2, 24.0, title,
                     SvgTextStyle{15.0, TextAnchor::Middle, "#000000", true});
            if (chosen.empty())
                svg.text(panelWidth * columns / 2, 60.0, "no solvable held-out problem",
                         SvgTextStyle{12.0, TextAnchor::Middle});
            for (std::size_t i = 0; i < chosen.size(); ++i)
            {
                const double left = panelWidth * (i % columns), top = 36.0 + panelHeight * (i / columns);
                const std::size_t j = chosen[i].solvable;
                const LabelledProblem &lp = solvableProblem(report, j);
                const std::size_t pick = t.rows[row].picks[j];
                svg.text(
                    left + 14.0, top + 22.0,
                    // The figure's title names the method; a panel is only as wide as its scene.
                    lp.problem->id() + ": " + (chosen[i].right ? "right" : "wrong") + " (picks " +
                        planners[pick] + ")",
                    SvgTextStyle{12.0, TextAnchor::Start, chosen[i].right ? "#1b7837" : "#b2182b", true});
                drawSceneFromAbove(svg, lp.problem->scene(), left + 14.0, top + 32.0, panelWidth - 28.0,
                                   sceneHeight);
                double y = top + 40.0 + sceneHeight + lineHeight;
                std::string truth = "true mean time (s):";
                const double best = bestTime(lp);
                for (std::size_t p = 0; p < planners.size(); ++p)
                {
                    truth += " " + planners[p] + " " + seconds(lp.meanSeconds[p]) +
                             (lp.meanSeconds[p] == best ? "*" : "") + (p + 1 < planners.size() ? "," : "");
                    if ((p + 1) % perLine == 0 || p + 1 == planners.size())
                    {
                        svg.text(left + 14.0, y, truth, SvgTextStyle{10.5});
                        y += lineHeight;
                        truth = "   ";
                    }
                }
                svg.text(left + 14.0, y,
                         "picks (* = fastest):", SvgTextStyle{10.5, TextAnchor::Start, "#444444"});
                for (std::size_t r : shownRows)
                {
                    y += lineHeight;
                    const std::size_t p = t.rows[r].picks[j];
                    svg.text(
                        left + 24.0, y,
                        t.rows[r].method + ": " + planners[p] + " " + seconds(lp.meanSeconds[p]) + " s" +
                            (lp.meanSeconds[p] == best ? " *" : ""),
                        SvgTextStyle{10.5, TextAnchor::Start, r == row ? "#000000" : "#444444", r == row});
                }
            }
            plot.svg = svg.document();
            return plot;
        }
    } // namespace

    std::string fileNamePart(const std::string &name)
    {
        std::string part;
        for (char c : name)
            part += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' ? c : '_';
        return part;
    }

    std::optional<std::size_t> illustratedMethod(const EvaluationReport &report)
    {
        const auto first = [&](auto &&accept) -> std::optional<std::size_t>
        {
            for (std::size_t m = 0; m < report.methods.size(); ++m)
                if (accept(report.methods[m]))
                    return m;
            return std::nullopt;
        };
        if (auto m = first([](const MethodScores &s) { return s.kind == "gnn" && s.task == "regress"; }))
            return m;
        if (auto m = first([](const MethodScores &s) { return s.kind == "gnn"; }))
            return m;
        return first([](const MethodScores &s) { return !s.source.empty(); });
    }

    std::vector<IllustrativeProblem> illustrativeProblems(const EvaluationReport &report, std::size_t row,
                                                          std::size_t perKind)
    {
        requireConsistent(report);
        const SelectionTable &t = report.table1;
        if (row >= t.rows.size())
            throw Error("evaluation plots: no Table I row " + std::to_string(row));
        const std::vector<std::string> &planners = plannersOf(report);
        const auto sbsIt = std::find(planners.begin(), planners.end(), t.sbsPlanner);
        if (sbsIt == planners.end())
            throw Error("evaluation plots: SBS planner '" + t.sbsPlanner + "' is not an evaluated planner");
        const std::size_t sbs = static_cast<std::size_t>(sbsIt - planners.begin());
        struct Candidate
        {
            double key;
            std::string id;
            std::size_t j;
        };
        std::vector<Candidate> right, wrong;
        for (std::size_t j = 0; j < t.solvable.size(); ++j)
        {
            const LabelledProblem &lp = solvableProblem(report, j);
            const double best = bestTime(lp), picked = lp.meanSeconds.at(t.rows[row].picks[j]);
            if (picked == best)
                right.push_back({lp.meanSeconds[sbs] - best, lp.problem->id(), j});
            else
                wrong.push_back({picked - best, lp.problem->id(), j});
        }
        const auto order = [](const Candidate &a, const Candidate &b)
        { return a.key != b.key ? a.key > b.key : a.id < b.id; };
        std::sort(right.begin(), right.end(), order);
        std::sort(wrong.begin(), wrong.end(), order);
        std::vector<IllustrativeProblem> chosen;
        for (std::size_t i = 0; i < std::min(perKind, right.size()); ++i)
            chosen.push_back({right[i].j, true});
        for (std::size_t i = 0; i < std::min(perKind, wrong.size()); ++i)
            chosen.push_back({wrong[i].j, false});
        return chosen;
    }

    std::vector<IllustrativeProblem> familyProblems(const EvaluationReport &report, std::size_t row)
    {
        requireConsistent(report);
        const SelectionTable &t = report.table1;
        if (row >= t.rows.size())
            throw Error("evaluation plots: no Table I row " + std::to_string(row));
        const std::vector<FamilySelection> families = selectionByFamily(report);
        if (families.empty())
            return {};
        const std::vector<std::string> &planners = plannersOf(report);
        const auto sbs = static_cast<std::size_t>(std::find(planners.begin(), planners.end(), t.sbsPlanner) -
                                                  planners.begin()); // checked above
        std::vector<IllustrativeProblem> chosen;
        for (const FamilySelection &f : families)
        {
            double largest = -1.0;
            std::size_t pick = 0;
            for (std::size_t j : f.solvable)
            {
                const LabelledProblem &lp = solvableProblem(report, j);
                const double difference =
                    std::fabs(lp.meanSeconds.at(t.rows[row].picks[j]) - lp.meanSeconds.at(sbs));
                if (difference > largest ||
                    (difference == largest && lp.problem->id() < solvableProblem(report, pick).problem->id()))
                {
                    largest = difference;
                    pick = j;
                }
            }
            const LabelledProblem &lp = solvableProblem(report, pick);
            chosen.push_back({pick, lp.meanSeconds.at(t.rows[row].picks[pick]) == bestTime(lp)});
        }
        return chosen;
    }

    std::vector<EvaluationPlot> evaluationPlots(const EvaluationReport &report)
    {
        requireConsistent(report);
        std::vector<EvaluationPlot> plots;
        std::set<std::string> files;
        for (std::size_t m = 0; m < report.methods.size(); ++m)
        {
            const MethodScores &method = report.methods[m];
            if (method.source.empty() || !method.ranksProblems)
                continue; // baselines and classifiers predict no times
            std::string file = "predicted_vs_true_" + fileNamePart(method.name) + ".svg";
            if (!files.insert(file).second)
                file = "predicted_vs_true_" + fileNamePart(method.name) + "_" + std::to_string(m) + ".svg";
            plots.push_back(predictedVsTrue(report, m, file));
        }
        if (!report.table1.solvable.empty())
        {
            plots.push_back(cumulativeRuntime(report));
            plots.push_back(winners(report));
            if (const auto row = illustratedMethod(report))
            {
                const std::string &method = report.table1.rows[*row].method;
                plots.push_back(problemDrawings(
                    report, *row, illustrativeProblems(report, *row),
                    "Held-out problems where " + method + " is right and where it is wrong",
                    {"problems.svg",
                     "Held-out problems where " + method +
                         " picks a fastest planner (largest saving against the SBS first) and where it does "
                         "not (largest regret first), with the true mean times and every method's pick.",
                     ""}));
                if (const std::vector<IllustrativeProblem> families = familyProblems(report, *row);
                    !families.empty())
                    plots.push_back(problemDrawings(
                        report, *row, families,
                        "One held-out problem per scene family: " + method + "'s pick",
                        {"scene_families.svg",
                         "One held-out problem per scene family, the one where " + method +
                             "'s pick and the SBS differ most, with the true mean times and every method's "
                             "pick.",
                         ""}));
            }
        }
        return plots;
    }
} // namespace ompl_portfolio

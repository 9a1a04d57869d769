// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/dataset/Bootstrap.h"
#include "ompl_portfolio/eval/SequenceSelection.h"
#include "ompl_portfolio/eval/ExecutionResults.h"
#include "ompl_portfolio/eval/MirrorSymmetry.h"
#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/nn/Applicability.h"
#include "ompl_portfolio/nn/RuntimePredictor.h"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// What a model file says about itself that an evaluation needs: its kind and task and the
    /// split it was trained on (its "training" record; see docs/formats.md).
    struct ModelRecord
    {
        std::string path;
        std::string kind, task;
        std::uint64_t splitSeed{0};
        double testFraction{0.0}, validationFraction{0.0};
        std::string dataFingerprint;
        std::vector<std::string> planners;
        /// Its `applicability` section, if it has one (hasApplicability).
        bool hasApplicability{false};
        Applicability applicability;
        /// The section has a `switch` (calibrated ranking: withCalibratedRanking).
        bool hasSwitch() const { return hasApplicability && !applicability.preferredPlanner.empty(); }
    };

    /// Read `path`'s record (and applicability section); throws Error naming the file and the
    /// missing or malformed field.
    ModelRecord readModelRecord(const std::string &path);

    /// Throws Error (one line naming both files and both values) unless every record has the split
    /// of the first: same split seed, test fraction and validation fraction.
    void requireSameSplit(const std::vector<ModelRecord> &records);

    /// One selection method's opinion on every held-out problem, the input of every table.
    /// Scores follow RuntimePredictor's rule (lower = faster), in the dataset's planner order.
    struct MethodScores
    {
        std::string name;   ///< row label, e.g. "Oracle" or a model file's stem
        std::string kind;   ///< "oracle", "sbs", "random", "least-obstacles" or a model's kind
        std::string task;   ///< a model's task ("regress", "classify"); empty for baselines
        std::string source; ///< the model file, empty for baselines
        /// True if scores of different problems are comparable (predicted times, obstacle counts,
        /// random numbers), so the method can pick the easiest of several problems (Table II).
        bool ranksProblems{false};
        /// Why the method is left out of Table II when ranksProblems is false.
        std::string table2Note;
        std::vector<std::vector<double>> scores; ///< [test problem][planner]
        std::vector<double> overheadSeconds;     ///< [test problem]: the selector's own time
    };

    /// Scores of a predictor on `problems` (dataset indices), mapped to the dataset's planner
    /// order. The overhead of a problem is the median wall time of `repetitions` predict() calls
    /// on its scene (the scene is built once, outside the timing: a planner has it anyway).
    /// Throws Error naming `origin` if the predictor's planners are not exactly the dataset's.
    MethodScores scoreWithPredictor(const RuntimePredictor &predictor, const std::string &origin,
                                    const RuntimeDataset &dataset, const std::vector<std::size_t> &problems,
                                    int repetitions);

    /// `model`'s row as the PortfolioPlanner ranks it with `record`'s `switch` section (clamped,
    /// then Applicability::rankingScores over `planners`, the dataset's; `model.ranksProblems`
    /// says whether its scores are log times), named "NAME (calibrated, margin M)": what the
    /// calibration changes on held-out problems.
    MethodScores withCalibratedRanking(const MethodScores &model, const Applicability &record,
                                       const std::vector<std::string> &planners);

    /// The oracle: true mean times as scores, no overhead.
    MethodScores oracleScores(const RuntimeDataset &dataset, const std::vector<std::size_t> &problems);

    /// A value with its bootstrap percentile interval (NaN value: undefined, e.g. no gap).
    struct Estimate
    {
        double value{std::numeric_limits<double>::quiet_NaN()};
        Interval interval;
    };

    /// Table I row: per-problem planner selection on the solvable held-out problems.
    struct SelectionRow
    {
        std::string method, kind, task;
        double totalSeconds{0.0};             ///< sum of the picks' true mean times
        double overheadSeconds{0.0};          ///< sum of the selector's own time
        double totalWithOverheadSeconds{0.0}; ///< totalSeconds + overheadSeconds
        Estimate gapClosed;                   ///< (SBS - total) / (SBS - oracle)
        Estimate gapClosedWithOverhead;       ///< (SBS - total with overhead) / (SBS - oracle)
        double par10Seconds{0.0};             ///< mean PAR10 time of the picks
        double mcpSeconds{0.0};               ///< mean (pick's time - best time)
        Estimate accuracy;                    ///< fraction of problems whose pick is a fastest planner
        /// gapClosed / SelectionTable::noiseCeiling (NaN without a ceiling); the interval is over
        /// the same resamples as both.
        Estimate fractionOfCeiling;
        std::vector<std::size_t> picks; ///< [SelectionTable::solvable entry] the chosen planner
    };

    /// Table I: one row per method, over the held-out problems some planner solves.
    struct SelectionTable
    {
        std::vector<SelectionRow> rows;
        std::string sbsPlanner;            ///< lowest total on the *training* split
        double sbsSeconds{0.0};            ///< its total on the solvable held-out problems
        double oracleSeconds{0.0};         ///< per-problem best, same problems
        std::size_t solvableProblems{0};   ///< problems the table covers
        std::vector<std::string> unsolved; ///< ids of held-out problems no planner solved (excluded)
        std::vector<std::size_t> solvable; ///< positions in split.test of the problems covered
        /// The noise ceiling: the gap closed by an oracle that picks by the means of the first
        /// half of each planner's runs, scored (with the SBS and the oracle) on the second half's.
        /// No selector can expect to close more with labels this noisy; the oracle's 1.0 is partly
        /// luck. NaN when some covered problem has a planner with fewer than 2 runs.
        Estimate noiseCeiling;
    };

    /// Table II: for each planner, the sum over iterations of the true time of the problem each
    /// method picks as easiest among 2-10 random held-out problems.
    struct EasiestProblemTable
    {
        std::vector<std::string> planners;
        std::vector<std::string> methods;        ///< the methods with ranksProblems
        std::vector<std::vector<double>> totals; ///< [planner][method] seconds
        std::vector<std::string> skipped;        ///< "method: reason" for methods left out
        std::size_t iterations{0};
        std::size_t minProblems{0}, maxProblems{0}; ///< after capping at the number of problems
        /// [planner] the noise ceiling as a ratio to the oracle: on the same draws, the problem
        /// with the lowest first-half mean, scored on the second half, over the lowest second-half
        /// mean (the best ratio a selector can expect with labels this noisy). Empty when a
        /// held-out problem has a planner with fewer than 2 runs.
        std::vector<double> noiseCeilingRatio;
    };

    /// Seeds and sizes of an evaluation. Every random choice is derived from `seed`.
    struct EvaluationOptions
    {
        std::uint64_t seed{1};
        std::size_t bootstrapResamples{1000};
        double confidence{0.95};
        std::size_t table2Iterations{1000};
        std::size_t table2MinProblems{2};
        std::size_t table2MaxProblems{10};
        std::string table3Planner{"RRTConnect"};              ///< whose times Table III sums
        std::size_t table3Conditions{100};                    ///< random initial conditions per length
        std::vector<std::size_t> table3SequenceLengths{3, 5}; ///< shortest-path sequence lengths
    };

    /// Table I over `split.test` (problems no planner solves are listed, not scored). The SBS is
    /// SingleBestPredictor::fromTraining on `split.train`. Ties in a method's scores are broken at
    /// random (seeded per method name). Bootstrap intervals resample the solvable problems, the
    /// same resamples for every method. Throws Error if a method does not cover split.test or no
    /// held-out problem is solvable.
    SelectionTable selectionTable(const RuntimeDataset &dataset, const DatasetSplit &split,
                                  const std::vector<MethodScores> &methods, const EvaluationOptions &options);

    /// Table II over `test` (all of them: an unsolvable problem is a legitimate hard candidate).
    /// Each iteration draws n uniform in [min, max] (capped at the number of problems) distinct
    /// problems, the same draws for every method; ties broken at random (seeded per method).
    EasiestProblemTable easiestProblemTable(const RuntimeDataset &dataset,
                                            const std::vector<std::size_t> &test,
                                            const std::vector<MethodScores> &methods,
                                            const EvaluationOptions &options);

    /// Table III over `test`: each held-out problem is a move from its start pose's cell to its goal
    /// pose's cell (problems with a pose in no cell are listed and left out). Methods with
    /// ranksProblems predict a move's cost as exp(score) for a regressor (task "regress": scores are
    /// log seconds) and the score itself otherwise (the oracle's true times, obstacle counts,
    /// random numbers); a sequence costs the sum. Triples by enumeration, then the shortest-path
    /// search for each of options.table3SequenceLengths; true times are options.table3Planner's
    /// mean times. Throws Error if that planner is not in the dataset or a method does not cover `test`.
    TampTable tampTable(const RuntimeDataset &dataset, const std::vector<std::size_t> &test,
                        const std::vector<MethodScores> &methods, const EvaluationOptions &options);

    /// Where the evaluation came from, reported verbatim.
    struct EvaluationSetup
    {
        std::string command;  ///< the command line that regenerates the report
        std::string database; ///< path
        std::string dataFingerprint;
        std::vector<std::string> planners;
        double timeoutSeconds{0.0};
        std::uint64_t splitSeed{0};
        double testFraction{0.0}, validationFraction{0.0};
        std::size_t trainProblems{0}, validationProblems{0}, testProblems{0};
        int timingRepetitions{0};
        std::vector<std::string> notes; ///< caveats, e.g. a model trained on other data
    };

    /// Everything `ompl_portfolio evaluate` reports. Later parts (real execution of the portfolio,
    /// its children and a parallel race) are added here as members beside the tables and written
    /// by evaluationJson / evaluationMarkdown.
    struct EvaluationReport
    {
        EvaluationSetup setup;
        EvaluationOptions options;
        std::vector<MethodScores> methods; ///< kept for the per-method overhead statistics
        SelectionTable table1;
        EasiestProblemTable table2;
        TampTable table3;
        /// [held-out problem] the problem and its labels, in the order of every method's scores.
        std::vector<LabelledProblem> heldOut;
        /// Real runs from a benchmark (`evaluate --execution DIR`), if given.
        std::optional<ExecutionResults> execution;
        /// Per model, how its predictions move under the mirror images of the held-out problems
        /// (mirrorSymmetry); empty for data of other families than nav2d.
        std::vector<MirrorSymmetry> symmetry;
    };

    /// Table I on the solvable held-out problems of one scene family (sceneFamilyOfLine() of a
    /// problem's line: the arm family's table_pick, box, ...): the SBS's (Table I's, the training
    /// split's single best) and the oracle's totals there, and each Table I row's.
    struct FamilySelection
    {
        std::string family;
        std::size_t problems{0};
        std::vector<std::size_t> solvable; ///< its problems: indices into table1.solvable
        double sbsSeconds{0.0}, oracleSeconds{0.0};
        std::vector<double> totalSeconds; ///< [Table I row]
        /// [Table I row] (SBS - total) / (SBS - oracle); NaN where the SBS is the oracle throughout.
        std::vector<double> gapClosed;
    };

    /// One entry per scene family, in name order; empty when the solvable held-out problems come
    /// from fewer than two scene families (nav2d has none).
    std::vector<FamilySelection> selectionByFamily(const EvaluationReport &report);

    /// Tables I, II and III for these methods.
    EvaluationReport evaluatePortfolio(const RuntimeDataset &dataset, const DatasetSplit &split,
                                       std::vector<MethodScores> methods, EvaluationSetup setup,
                                       const EvaluationOptions &options);

    /// One JSON object: setup, seeds, "table1" {method: {total_s, total_with_overhead_s,
    /// gap_closed, par10, mcp, accuracy, ...}}, "table2" {planner: {method: {total_s,
    /// ratio_to_oracle}}}, "table3" {method: {total_s, ratio_to_oracle, ...}} with "table3_setup"
    /// and "sequences" {length: {..., methods}}, and with real runs "execution" {method: {wall_s,
    /// cpu_s, solved_fraction, ...}} and "execution_setup", and for nav2d data "symmetry" {model:
    /// {problems, choice_changed, choice_changed_fraction, largest_spread, spread {planner: {mean,
    /// median}}}} with "symmetry_setup". NaN values are written as null.
    /// Documented in docs/formats.md.
    std::string evaluationJson(const EvaluationReport &report);

    /// The Markdown report: command, seeds, split sizes, SBS/oracle ratio, unsolved problems, Tables
    /// I-III, and how each number is computed.
    std::string evaluationMarkdown(const EvaluationReport &report);
} // namespace ompl_portfolio

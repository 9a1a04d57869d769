// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/nn/train/TreeTrainer.h"
#include "ompl_portfolio/nn/train/FcTrainer.h"
#include "ompl_portfolio/nn/train/GnnTrainer.h"
#include "ompl_portfolio/problems/Nav2dMirror.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace ompl_portfolio::cli
{
    namespace
    {
        /// "64,64/32,32" -> {{64, 64}, {32, 32}}; anything else ("64/", "64,,32", "+64", " 64") is an
        /// Error naming the option, never a silently dropped layer.
        std::vector<std::vector<int>> parseLayers(const std::string &text, const char *option)
        {
            const auto bad = [&]
            {
                return Error(std::string(option) +
                             " must be widths like 64,64/32,32 (each in [1, 65536]), got '" + text + "'");
            };
            std::vector<std::vector<int>> layers;
            std::stringstream layerStream(text);
            std::string layer;
            while (std::getline(layerStream, layer, '/'))
            {
                std::vector<int> widths;
                std::stringstream widthStream(layer);
                std::string width;
                while (std::getline(widthStream, width, ','))
                {
                    std::size_t used = 0;
                    int w = 0;
                    try
                    {
                        w = std::stoi(width, &used);
                    }
                    catch (const std::logic_error &)
                    {
                        used = 0;
                    }
                    if (used != width.size() || w < 1 || w > 65536)
                        throw bad();
                    widths.push_back(w);
                }
                layers.push_back(widths);
            }
            // Written back, the widths must give the text again: no empty layer or width, no sign.
            std::string canonical;
            for (std::size_t l = 0; l < layers.size(); ++l)
                for (std::size_t i = 0; i < layers[l].size(); ++i)
                    canonical += (i == 0 ? (l == 0 ? "" : "/") : ",") + std::to_string(layers[l][i]);
            if (layers.empty() || canonical != text ||
                std::any_of(layers.begin(), layers.end(),
                            [](const std::vector<int> &l) { return l.empty(); }))
                throw bad();
            return layers;
        }
    } // namespace

    void addTrainCommand(CLI::App &app)
    {
        struct Options
        {
            std::string db, out, model{"gnn"}, task{"regress"}, edgeConv{"64,64/32,32"}, head{"64"},
                aggregation{"mean"}, readout{"mean"}, globalFeatures{"auto"}, globalBranch{"32"},
                schema{"auto"}, augment{"none"};
            std::vector<std::string> planners;
            TrainOptions train;
            FcTrainOptions fc; ///< only its grid settings are read from the command line
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand("train", "Train a runtime predictor on a label database");
        cmd->add_option("--db", o->db, "Label database")->required();
        cmd->add_option("--out", o->out, "Model file to write")->required();
        cmd->add_option("--model", o->model,
                        "Model kind: gnn, trees (gradient-boosted trees on hand-made features), or fc "
                        "(the paper's fully-connected occupancy-grid baseline)")
            ->check(CLI::IsMember({"gnn", "trees", "fc"}))
            ->capture_default_str();
        cmd->add_option("--task", o->task,
                        "classify (which planner is fastest) or regress (log time per planner)")
            ->check(CLI::IsMember({"classify", "regress"}))
            ->capture_default_str();
        cmd->add_option("--planners", o->planners, "Planners (default: all in the database)")->delimiter(',');
        cmd->add_option("--edge-conv", o->edgeConv,
                        "EdgeConv MLP widths, layers separated by '/' (paper: 512,512/256,256)")
            ->capture_default_str();
        cmd->add_option("--head", o->head, "Hidden widths of the head (paper: 512)")->capture_default_str();
        cmd->add_option("--aggregation", o->aggregation,
                        "EdgeConv: sum (the paper's) or mean of the messages arriving at a node (mean trains "
                        "the paper-size network)")
            ->check(CLI::IsMember({"sum", "mean"}))
            ->capture_default_str();
        cmd->add_option("--readout", o->readout,
                        "Per-layer readout over a graph's nodes: sum (the paper's), mean, or sqrt "
                        "(sum / sqrt(nodes))")
            ->check(CLI::IsMember({"sum", "mean", "sqrt"}))
            ->capture_default_str();
        cmd->add_option("--global-features", o->globalFeatures,
                        "gnn: per-problem inputs beside the graph, through a fully-connected branch: none, "
                        "hand-made (the planar tree baseline's features), joints (an arm's start and goal "
                        "joint values, the paper's joint branch); auto: joints for arm data, else none")
            ->check(CLI::IsMember({"auto", "none", "hand-made", "joints"}))
            ->capture_default_str();
        cmd->add_option("--schema", o->schema,
                        "gnn: node features, planar8 or spatial13 (the paper's 2D and 3D graphs); auto: "
                        "spatial13 with k = 4 (unless --k is given) for 3D scenes, else planar8")
            ->check(CLI::IsMember({"auto", "planar8", "spatial13"}))
            ->capture_default_str();
        cmd->add_option("--global-branch", o->globalBranch, "gnn: widths of the global features' branch")
            ->capture_default_str();
        cmd->add_option("--grid", o->fc.grid.resolution, "fc: occupancy grid cells per side")
            ->capture_default_str();
        cmd->add_option("--grid-samples", o->fc.grid.samples, "fc: sample points per grid cell and axis")
            ->capture_default_str();
        cmd->add_option("--augment", o->augment,
                        "gnn, fc: extra training examples, with the problem's labels; mirror (nav2d only) "
                        "adds the three mirror images of every training problem (about the workspace centre "
                        "in x, in y, and both); sensed adds every training problem as a simulated depth camera "
                        "shows it (the obstacles segmented from an octree of its scans); mirror+sensed both; "
                        "validation and test problems are never augmented")
            ->check(CLI::IsMember({"none", "mirror", "sensed", "mirror+sensed"}))
            ->capture_default_str();
        cmd->add_option("--k", o->train.graph.k, "Neighbours per node")->capture_default_str();
        cmd->add_option("--epochs", o->train.epochs, "Maximum epochs")->capture_default_str();
        cmd->add_option("--batch", o->train.batchSize, "Graphs per mini-batch")->capture_default_str();
        cmd->add_option("--lr", o->train.learningRate, "Adam learning rate")->capture_default_str();
        cmd->add_option("--relative-weight", o->train.relativeWeight,
                        "Regression: weight of a loss on per-problem centred log-time residuals")
            ->capture_default_str();
        cmd->add_option("--patience", o->train.patience, "Early stopping patience (epochs)")
            ->capture_default_str();
        cmd->add_option("--seed", o->train.seed, "Initialisation and shuffling seed")->capture_default_str();
        cmd->add_option("--split-seed", o->train.splitSeed, "Train/validation/test split seed")
            ->capture_default_str();
        cmd->callback(
            [o, cmd]
            {
                TrainOptions options = o->train;
                options.task = predictionTaskFromString(o->task);
                options.edgeConv = parseLayers(o->edgeConv, "--edge-conv");
                const auto head = parseLayers(o->head, "--head");
                if (head.size() != 1)
                    throw Error("--head must be one list of widths, e.g. 64 or 128,64");
                options.head = head[0];
                options.aggregation = aggregationFromString(o->aggregation);
                options.readout = readoutFromString(o->readout);
                const bool kGiven = cmd->count("--k") > 0;
                const auto branch = parseLayers(o->globalBranch, "--global-branch");
                if (branch.size() != 1)
                    throw Error("--global-branch must be one list of widths, e.g. 32 or 64,32");
                options.globalBranch = branch[0];
                options.augmentation = augmentationFromString(o->augment);
                if (options.augmentation != Augmentation::None && o->model == "trees")
                    throw Error("--augment is for --model gnn or fc, not trees (their trainer fits the problems as "
                                "they are)");
                options.onEpoch = [](const EpochReport &r)
                {
                    std::printf("epoch %3d  train loss %.4f  val loss %.4f  val selected %.3f s  val "
                                "accuracy %.3f  %.2f s%s\n",
                                r.epoch, r.trainLoss, r.validationLoss, r.validationSelectedSeconds,
                                r.validationAccuracy, r.seconds, r.improved ? "  *" : "");
                    std::fflush(stdout);
                };
                const LabelDatabase db(o->db, LabelDatabase::Mode::ReadOnly);
                const RuntimeDataset dataset = loadDataset(db, o->planners);
                if (dataset.problems.empty())
                    throw Error("label database '" + o->db + "' has no labelled problems for these planners");
                if (options.augmentation == Augmentation::Mirror ||
                    options.augmentation == Augmentation::MirrorAndSensed)
                    for (const LabelledProblem &lp : dataset.problems)
                        if (lp.problem->family() != "nav2d")
                            throw Error("--augment " + o->augment + " needs nav2d problems; label database '" + o->db +
                                        "' holds problem '" + lp.problem->id() + "' of family '" +
                                        lp.problem->family() + "'");
                const Scene first = dataset.problems.front().problem->scene();
                options.globalFeatures = o->globalFeatures == "auto"
                                             ? (first.robot ? GlobalFeatures::Joints : GlobalFeatures::None)
                                             : globalFeaturesFromString(o->globalFeatures);
                const bool spatial =
                    o->schema == "spatial13" || (o->schema == "auto" && first.dimension == 3);
                options.graph.schema = spatial ? FeatureSchema::Spatial13 : FeatureSchema::Planar8;
                if (spatial && o->schema == "auto" && !kGiven)
                    options.graph.k = 4; // the paper's 3D graphs
                if (o->model == "trees")
                {
                    if (options.task != PredictionTask::Regress)
                        throw Error("--model trees predicts times: use --task regress");
                    TreeOptions trees;
                    trees.seed = options.seed;
                    trees.splitSeed = options.splitSeed;
                    const TreeModel model = trainTrees(dataset, trees);
                    model.save(o->out);
                    std::printf("trained gradient-boosted trees on %zu problems; wrote %s\n",
                                dataset.problems.size(), o->out.c_str());
                    std::printf("held-out metrics: %s\n", model.metricsJson.c_str());
                    return;
                }
                if (o->model == "fc")
                {
                    FcTrainOptions fc = o->fc;
                    static_cast<FitOptions &>(fc) = options;
                    const FcTrainResult result = trainFc(dataset, fc);
                    result.model.save(o->out);
                    std::printf("trained the fully-connected baseline (%d x %d grid, %d x %d samples per "
                                "cell) on %zu problems (%zu "
                                "validation, %zu test) in %.1f s, %.0f examples/s; wrote %s\n",
                                fc.grid.resolution, fc.grid.resolution, fc.grid.samples, fc.grid.samples,
                                result.split.train.size(), result.split.validation.size(),
                                result.split.test.size(), result.seconds, result.examplesPerSecond,
                                o->out.c_str());
                    std::printf("held-out metrics: %s\n", result.model.metricsJson.c_str());
                    return;
                }
                const TrainResult result = trainGnn(dataset, options);
                result.model.save(o->out);
                const std::string images =
                    options.augmentation == Augmentation::None
                        ? ""
                        : " (" + std::string(toString(options.augmentation)) + " augmentation)";
                std::printf("trained on %zu problems%s (%zu validation, %zu test) in %.1f s, %.0f graphs/s; "
                            "wrote %s\n",
                            result.split.train.size(), images.c_str(), result.split.validation.size(),
                            result.split.test.size(), result.seconds, result.graphsPerSecond, o->out.c_str());
                std::printf("held-out metrics: %s\n", result.model.metricsJson.c_str());
            });
    }
} // namespace ompl_portfolio::cli

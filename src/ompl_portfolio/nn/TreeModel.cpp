// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/TreeModel.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/graph/ProblemFeatures.h"
#include "../core/JsonNesting.h"
#include "ModelDocument.h"
#include "XgboostHandles.h"

#include <nlohmann/json.hpp>
#include <xgboost/c_api.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <utility>
#include <vector>

namespace ompl_portfolio
{
    using nlohmann::ordered_json;
    using xgboost::check;
    using xgboost::Matrix;

    namespace
    {
        /// Checks an XGBoost 1.7 JSON booster (gbtree, one regression target) field by field before
        /// XGBoost sees it: XGBoost trusts its own files, and an out-of-range split index or child
        /// id reads out of bounds inside it. Throws Error("booster B: field 'F' ...").
        class BoosterChecker
        {
        public:
            BoosterChecker(std::size_t booster, std::size_t features) : booster_(booster), features_(features)
            {
            }

            void check(const std::string &text) const
            {
                ordered_json j;
                try
                {
                    requireJsonNesting(text);
                    j = ordered_json::parse(text);
                }
                catch (const Error &e)
                {
                    fail("", e.what());
                }
                catch (const nlohmann::json::exception &e)
                {
                    fail("", std::string("not valid JSON (") + e.what() + ")");
                }
                const ordered_json &version = at(j, "version", "");
                if (!version.is_array() || version.size() != 3 ||
                    !std::all_of(version.begin(), version.end(),
                                 [](const ordered_json &v) { return v.is_number_unsigned(); }))
                    fail("version", "must be an array of 3 non-negative integers");
                const ordered_json &learner = object(j, "learner", "");
                for (const char *names : {"feature_names", "feature_types"})
                {
                    const ordered_json &list = at(learner, names, "learner.");
                    if (!list.is_array() || !(list.empty() || list.size() == features_) ||
                        !std::all_of(list.begin(), list.end(),
                                     [](const ordered_json &v) { return v.is_string(); }))
                        fail(std::string("learner.") + names,
                             "must be an array of " + std::to_string(features_) + " names or empty");
                }
                const ordered_json &param = object(learner, "learner_model_param", "learner.");
                requireNumberText(param, "num_feature", "learner.learner_model_param.", features_);
                requireNumberText(param, "num_class", "learner.learner_model_param.", 0);
                if (param.contains("num_target"))
                    requireNumberText(param, "num_target", "learner.learner_model_param.", 1);
                const std::string baseScore = string(param, "base_score", "learner.learner_model_param.");
                if (!finiteNumberText(baseScore))
                    fail("learner.learner_model_param.base_score",
                         "must be a finite number, found '" + baseScore + "'");
                const ordered_json &objective = object(learner, "objective", "learner.");
                if (string(objective, "name", "learner.objective.") != "reg:squarederror")
                    fail("learner.objective.name", "must be \"reg:squarederror\"");

                const ordered_json &gradient = object(learner, "gradient_booster", "learner.");
                if (string(gradient, "name", "learner.gradient_booster.") != "gbtree")
                    fail("learner.gradient_booster.name", "must be \"gbtree\"");
                const std::string modelPath = "learner.gradient_booster.model.";
                const ordered_json &model = object(gradient, "model", "learner.gradient_booster.");
                const ordered_json &trees = at(model, "trees", modelPath);
                if (!trees.is_array() || trees.size() > kMaxTrees)
                    fail(modelPath + "trees",
                         "must be an array of at most " + std::to_string(kMaxTrees) + " trees");
                const ordered_json &gbtreeParam = object(model, "gbtree_model_param", modelPath);
                requireNumberText(gbtreeParam, "num_trees", modelPath + "gbtree_model_param.", trees.size());
                requireNumberText(gbtreeParam, "num_parallel_tree", modelPath + "gbtree_model_param.", 1);
                if (gbtreeParam.contains("size_leaf_vector"))
                    requireNumberText(gbtreeParam, "size_leaf_vector", modelPath + "gbtree_model_param.", 0);
                const ordered_json &treeInfo = at(model, "tree_info", modelPath);
                if (!treeInfo.is_array() || treeInfo.size() != trees.size() ||
                    !std::all_of(treeInfo.begin(), treeInfo.end(),
                                 [](const ordered_json &v) { return v == 0; }))
                    fail(modelPath + "tree_info", "must hold one 0 per tree (one output group)");
                for (std::size_t t = 0; t < trees.size(); ++t)
                    checkTree(trees[t], t, modelPath + "trees[" + std::to_string(t) + "].");
            }

        private:
            static constexpr std::size_t kMaxTrees = 100000;
            static constexpr std::size_t kMaxNodes = 1u << 24;
            static constexpr std::int64_t kNoParent = 2147483647; // XGBoost's root parent

            void checkTree(const ordered_json &tree, std::size_t index, const std::string &path) const
            {
                if (!tree.is_object())
                    fail(path.substr(0, path.size() - 1), "must be an object");
                const ordered_json &id = at(tree, "id", path);
                if (!id.is_number_unsigned() || id.get<std::uint64_t>() != index)
                    fail(path + "id", "must be " + std::to_string(index));
                const ordered_json &param = object(tree, "tree_param", path);
                const std::size_t nodes = numberText(param, "num_nodes", path + "tree_param.");
                if (nodes < 1 || nodes > kMaxNodes)
                    fail(path + "tree_param.num_nodes", "must be in [1, " + std::to_string(kMaxNodes) + "]");
                requireNumberText(param, "num_feature", path + "tree_param.", features_);
                requireNumberText(param, "num_deleted", path + "tree_param.", 0);
                requireNumberText(param, "size_leaf_vector", path + "tree_param.", 0);

                const auto left = integers(tree, "left_children", nodes, path);
                const auto right = integers(tree, "right_children", nodes, path);
                const auto parents = integers(tree, "parents", nodes, path);
                const auto splitIndices = integers(tree, "split_indices", nodes, path);
                const auto splitType = integers(tree, "split_type", nodes, path);
                const auto defaultLeft = integers(tree, "default_left", nodes, path);
                for (const char *key : {"split_conditions", "base_weights", "loss_changes", "sum_hessian"})
                    finiteNumbers(tree, key, nodes, path);
                for (const char *key :
                     {"categories", "categories_nodes", "categories_segments", "categories_sizes"})
                {
                    const ordered_json &list = at(tree, key, path);
                    if (!list.is_array() || !list.empty())
                        fail(path + key, "must be empty (categorical splits are not used)");
                }
                if (parents[0] != kNoParent)
                    fail(path + "parents[0]",
                         "must be " + std::to_string(kNoParent) + " (the root has no parent)");
                std::vector<bool> reached(nodes, false);
                reached[0] = true;
                for (std::size_t i = 0; i < nodes; ++i)
                {
                    const std::string node = "[" + std::to_string(i) + "]";
                    if (!reached[i])
                        fail(path + "parents" + node,
                             "node " + std::to_string(i) + " is not a child of an earlier node");
                    if (splitIndices[i] < 0 || static_cast<std::size_t>(splitIndices[i]) >= features_)
                        fail(path + "split_indices" + node, "must be a feature index in [0, " +
                                                                std::to_string(features_) + "), found " +
                                                                std::to_string(splitIndices[i]));
                    if (splitType[i] != 0)
                        fail(path + "split_type" + node, "must be 0 (numerical split)");
                    if (defaultLeft[i] != 0 && defaultLeft[i] != 1)
                        fail(path + "default_left" + node, "must be 0 or 1");
                    if (left[i] == -1 && right[i] == -1)
                        continue; // a leaf
                    for (const auto &[key, child] :
                         {std::pair<const char *, std::int64_t>{"left_children", left[i]},
                          {"right_children", right[i]}})
                    {
                        // Children come after their parent (XGBoost allocates them so), once each.
                        if (child <= static_cast<std::int64_t>(i) ||
                            child >= static_cast<std::int64_t>(nodes) ||
                            reached[static_cast<std::size_t>(child)])
                            fail(path + key + node, "must be -1 for a leaf or an unused node id in (" +
                                                        std::to_string(i) + ", " + std::to_string(nodes) +
                                                        "), found " + std::to_string(child));
                        if (parents[static_cast<std::size_t>(child)] != static_cast<std::int64_t>(i))
                            fail(path + "parents[" + std::to_string(child) + "]",
                                 "must be " + std::to_string(i));
                        reached[static_cast<std::size_t>(child)] = true;
                    }
                }
            }

            [[noreturn]] void fail(const std::string &field, const std::string &what) const
            {
                throw Error("booster " + std::to_string(booster_) +
                            (field.empty() ? "" : ": field '" + field + "'") + (field.empty() ? ": " : " ") +
                            what);
            }

            const ordered_json &at(const ordered_json &j, const char *key, const std::string &path) const
            {
                if (!j.is_object() || !j.contains(key))
                    fail("", "missing field '" + path + key + "'");
                return j.at(key);
            }

            const ordered_json &object(const ordered_json &j, const char *key, const std::string &path) const
            {
                const ordered_json &v = at(j, key, path);
                if (!v.is_object())
                    fail(path + key, "must be an object");
                return v;
            }

            std::string string(const ordered_json &j, const char *key, const std::string &path) const
            {
                const ordered_json &v = at(j, key, path);
                if (!v.is_string())
                    fail(path + key, "must be a string");
                return v.get<std::string>();
            }

            static bool finiteNumberText(const std::string &text)
            {
                char *end = nullptr;
                errno = 0;
                const double value = std::strtod(text.c_str(), &end);
                return !text.empty() && end == text.c_str() + text.size() && errno == 0 &&
                       std::isfinite(value);
            }

            /// XGBoost writes its parameters as decimal strings ("10").
            std::size_t numberText(const ordered_json &j, const char *key, const std::string &path) const
            {
                const std::string text = string(j, key, path);
                if (text.empty() || text.size() > 9 ||
                    text.find_first_not_of("0123456789") != std::string::npos)
                    fail(path + key, "must be a decimal count, found '" + text + "'");
                return static_cast<std::size_t>(std::stoul(text));
            }

            void requireNumberText(const ordered_json &j, const char *key, const std::string &path,
                                   std::size_t expected) const
            {
                if (numberText(j, key, path) != expected)
                    fail(path + key, "must be \"" + std::to_string(expected) + "\"");
            }

            std::vector<std::int64_t> integers(const ordered_json &j, const char *key, std::size_t count,
                                               const std::string &path) const
            {
                const ordered_json &list = at(j, key, path);
                if (!list.is_array() || list.size() != count)
                    fail(path + key,
                         "must be an array of " + std::to_string(count) + " integers (num_nodes)");
                std::vector<std::int64_t> values;
                values.reserve(count);
                for (const ordered_json &v : list)
                {
                    if (!v.is_number_integer() || v.get<std::int64_t>() < -1 ||
                        v.get<std::int64_t>() > kNoParent)
                        fail(path + key, "must hold integers in [-1, " + std::to_string(kNoParent) + "]");
                    values.push_back(v.get<std::int64_t>());
                }
                return values;
            }

            void finiteNumbers(const ordered_json &j, const char *key, std::size_t count,
                               const std::string &path) const
            {
                const ordered_json &list = at(j, key, path);
                if (!list.is_array() || list.size() != count)
                    fail(path + key, "must be an array of " + std::to_string(count) + " numbers (num_nodes)");
                for (const ordered_json &v : list)
                    if (!v.is_number() || !std::isfinite(v.get<double>()) ||
                        std::abs(v.get<double>()) > static_cast<double>(std::numeric_limits<float>::max()))
                        fail(path + key, "must hold finite float32 numbers");
            }

            std::size_t booster_;
            std::size_t features_;
        };
    } // namespace

    void TreeModel::BoosterFree::operator()(void *booster) const
    {
        XGBoosterFree(booster);
    }

    std::string TreeModel::singleBestPlanner() const
    {
        return singleBestFromMetrics(metricsJson, planners_);
    }

    std::vector<double> TreeModel::predict(const Scene &scene) const
    {
        if (featureSetOf(scene) != featureSet_)
            throw Error(std::string("the model reads ") + toString(featureSet_) +
                        " hand-made features; this is " +
                        (featureSet_ == FeatureSet::Planar ? "an arm scene" : "not an arm scene"));
        const std::vector<float> features = handMadeFeatures(scene);
        std::lock_guard<std::mutex> lock(*mutex_);
        const Matrix row(features, features.size());
        std::vector<double> scores;
        for (const Booster &booster : boosters_)
        {
            bst_ulong length = 0;
            const float *result = nullptr;
            check(XGBoosterPredict(booster.get(), row.handle, 0, 0, 0, &length, &result), "predict");
            if (length != 1)
                throw Error("XGBoost predict: expected one value per row");
            scores.push_back(static_cast<double>(result[0]));
        }
        return scores;
    }

    std::string TreeModel::toText() const
    {
        ordered_json j;
        j["format"] = kFormat;
        j["kind"] = "trees";
        j["task"] = "regress";
        j["planners"] = planners_;
        j["features"] = handMadeFeatureNames(featureSet_);
        j["training"] = ordered_json::parse(trainingJson);
        j["metrics"] = ordered_json::parse(metricsJson);
        j["boosters"] = boosterJson_;
        return sealedModelText(j);
    }

    TreeModel TreeModel::fromText(const std::string &text, const std::string &origin)
    {
        return fromDocument(parseModelDocument(text, origin));
    }

    TreeModel TreeModel::fromDocument(const ModelDocument &document)
    {
        const std::string &origin = document.origin;
        auto fail = [&origin](const std::string &what) -> Error
        { return Error("model '" + origin + "': " + what); };
        const ordered_json &j = document.json;
        ModelReader(origin).requireKind(j, "trees");
        const bool planar =
            j.contains("features") && j["features"] == ordered_json(handMadeFeatureNames(FeatureSet::Planar));
        if (!planar &&
            !(j.contains("features") && j["features"] == ordered_json(handMadeFeatureNames(FeatureSet::Arm))))
            throw fail("the model was trained on other features than this program computes");
        if (!j.contains("planners") || !j["planners"].is_array() || j["planners"].empty() ||
            !j.contains("boosters") || !j["boosters"].is_array() ||
            j["boosters"].size() != j["planners"].size())
            throw fail("fields 'planners' and 'boosters' must be arrays of the same, non-zero length");
        if (!j.contains("training") || !j["training"].is_object() || !j.contains("metrics") ||
            !j["metrics"].is_object())
            throw fail("fields 'training' and 'metrics' must be objects");
        TreeModel model;
        model.featureSet_ = planar ? FeatureSet::Planar : FeatureSet::Arm;
        for (const auto &name : j["planners"])
        {
            if (!name.is_string() || name.get<std::string>().empty())
                throw fail("field 'planners' must hold non-empty names");
            if (std::find(model.planners_.begin(), model.planners_.end(), name.get<std::string>()) !=
                model.planners_.end())
                throw fail("field 'planners' names '" + name.get<std::string>() + "' twice");
            model.planners_.push_back(name.get<std::string>());
        }
        for (std::size_t b = 0; b < j["boosters"].size(); ++b)
        {
            const ordered_json &booster = j["boosters"][b];
            if (!booster.is_string())
                throw fail("field 'boosters' must hold XGBoost JSON models");
            const std::string bytes = booster.get<std::string>();
            try
            {
                BoosterChecker(b, handMadeFeatureNames(model.featureSet_).size()).check(bytes);
            }
            catch (const Error &e)
            {
                throw fail(std::string("field 'boosters': ") + e.what());
            }
            BoosterHandle handle = nullptr;
            check(XGBoosterCreate(nullptr, 0, &handle), "create");
            Booster owned(handle);
            if (XGBoosterLoadModelFromBuffer(handle, bytes.data(), bytes.size()) != 0)
                throw fail("field 'boosters': booster " + std::to_string(b) +
                           " does not load: " + xgboost::lastError());
            // One thread per prediction, like the GNN: XGBoost's default OpenMP team costs tens of
            // milliseconds per call on a loaded machine, which is more than the selection saves.
            check(XGBoosterSetParam(handle, "nthread", "1"), "parameter");
            model.boosterJson_.push_back(bytes);
            model.boosters_.push_back(std::move(owned));
        }
        model.trainingJson = j["training"].dump();
        model.metricsJson = j["metrics"].dump();
        return model;
    }

    TreeModel TreeModel::load(const std::string &path)
    {
        return fromText(readFile(path, "model"), path);
    }

    void TreeModel::save(const std::string &path) const
    {
        writeFileAtomically(path, toText(), "model");
    }
} // namespace ompl_portfolio

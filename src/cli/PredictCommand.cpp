// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/nn/GnnModel.h"
#include "ompl_portfolio/problems/ProblemFile.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace ompl_portfolio::cli
{
    void addPredictCommand(CLI::App &app)
    {
        struct Options
        {
            std::string model, problems;
            bool json{false};
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand("predict", "Predict planner rankings (and times) for problems");
        cmd->add_option("--model", o->model, "Model file")->required();
        cmd->add_option("--problems", o->problems, "Problem file (.jsonl)")->required();
        cmd->add_flag("--json", o->json, "One JSON object per problem");
        cmd->callback(
            [o]
            {
                const std::unique_ptr<RuntimePredictor> predictor = loadPredictor(o->model);
                const RuntimePredictor &model = *predictor;
                const auto problems = readProblemFile(o->problems);
                const auto &names = model.planners();
                for (const ProblemRecord &record : problems)
                {
                    const Scene scene = record.problem->scene();
                    const auto start = std::chrono::steady_clock::now();
                    std::vector<double> scores;
                    try
                    {
                        scores = model.predict(scene);
                    }
                    catch (const Error &e)
                    {
                        throw Error("problem '" + record.problem->id() + "' of '" + o->problems + "': " + e.what());
                    }
                    const double micros =
                        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                            .count();
                    // A NaN or a time beyond a double (exp of a score > 709, far outside anything the
                    // model was trained on) would print as "nan"/"inf" with exit 0.
                    for (std::size_t i = 0; i < scores.size(); ++i)
                        if (!std::isfinite(predictedValue(scores[i], model.predictsTime())))
                            throw Error("model '" + o->model + "' predicts no finite " +
                                        (model.predictsTime() ? "time" : "probability") + " for planner '" +
                                        names[i] + "' on problem '" + record.problem->id() + "' of '" + o->problems +
                                        "' (score " + std::to_string(scores[i]) +
                                        "; the problem is far outside the model's training data)");
                    const std::vector<std::size_t> order = rankingOf(scores);
                    if (o->json)
                    {
                        nlohmann::ordered_json j;
                        j["id"] = record.problem->id();
                        j["ranking"] = nlohmann::ordered_json::array();
                        for (std::size_t i : order)
                            j["ranking"].push_back(names[i]);
                        nlohmann::ordered_json values;
                        for (std::size_t i = 0; i < names.size(); ++i)
                            values[names[i]] = predictedValue(scores[i], model.predictsTime());
                        j[model.predictsTime() ? "predicted_s" : "probability"] = values;
                        j["inference_us"] = micros;
                        std::printf("%s\n", j.dump().c_str());
                        continue;
                    }
                    std::printf("%s:", record.problem->id().c_str());
                    for (std::size_t i : order)
                        std::printf(model.predictsTime() ? " %s %.4fs" : " %s p=%.3f", names[i].c_str(),
                                    predictedValue(scores[i], model.predictsTime()));
                    std::printf("  (%.1f us)\n", micros);
                }
            });
    }
} // namespace ompl_portfolio::cli

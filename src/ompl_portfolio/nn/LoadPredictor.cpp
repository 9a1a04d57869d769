// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/baselines/TreeModel.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/nn/GnnModel.h"

#include <nlohmann/json.hpp>

namespace ompl_portfolio
{
    std::unique_ptr<RuntimePredictor> loadPredictor(const std::string &path)
    {
        const std::string text = readFile(path, "model");
        std::string kind;
        try
        {
            const auto j = nlohmann::json::parse(text);
            if (j.is_object() && j.contains("kind") && j["kind"].is_string())
                kind = j["kind"].get<std::string>();
        }
        catch (const nlohmann::json::exception &)
        {
            // Reported below by the model reader, with its details.
        }
        if (kind == "trees")
            return std::make_unique<TreeModel>(TreeModel::fromText(text, path));
        return std::make_unique<GnnModel>(GnnModel::fromText(text, path));
    }
} // namespace ompl_portfolio

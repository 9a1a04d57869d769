// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/ModelRegistry.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/nn/DefaultModel.h"

#include <ompl/util/Console.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <sstream>

namespace ompl_portfolio
{
    struct ModelRegistry::State
    {
        mutable std::mutex mutex;
        std::vector<std::shared_ptr<const RegisteredModel>> models; ///< most recent first
    };

    namespace
    {
        std::shared_ptr<const RegisteredModel> registered(const std::string &text, const std::string &origin)
        {
            auto model = std::make_shared<RegisteredModel>();
            model->origin = origin;
            model->predictor = predictorFromText(text, origin);
            auto record = std::make_shared<Applicability>();
            if (applicabilityOfModel(text, origin, *record))
                model->applicability = std::move(record);
            return model;
        }

        bool fitsKind(const RegisteredModel &model, const std::string &kind)
        {
            const auto &kinds = model.applicability->sceneKinds;
            return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
        }
    } // namespace

    ModelRegistry::ModelRegistry() : state_(std::make_shared<State>())
    {
        state_->models.push_back(registered(defaultModelText(), "the compiled-in default model"));
        for (const CompiledModel &compiled : compiledModels())
        {
            // CMake refuses a compiled-in model without a record; a record that does not
            // parse is still left out here rather than taking the process down.
            const std::string origin = "the compiled-in model " + compiled.fileName;
            try
            {
                std::shared_ptr<const RegisteredModel> model = registered(compiled.text(), origin);
                if (!model->applicability)
                    throw Error("it has no applicability record");
                state_->models.insert(state_->models.begin(), std::move(model));
            }
            catch (const std::exception &e)
            {
                OMPL_ERROR("leaving out %s: %s", origin.c_str(), e.what());
            }
        }
        if (const char *paths = std::getenv("OMPL_PORTFOLIO_MODELS"))
        {
            std::stringstream list(paths);
            for (std::string path; std::getline(list, path, ':');)
            {
                if (path.empty())
                    continue;
                try
                {
                    add(path);
                }
                catch (const std::exception &e)
                {
                    OMPL_WARN("OMPL_PORTFOLIO_MODELS: leaving out '%s': %s", path.c_str(), e.what());
                }
            }
        }
    }

    ModelRegistry &ModelRegistry::instance()
    {
        static ModelRegistry registry;
        return registry;
    }

    void ModelRegistry::add(const std::string &path)
    {
        std::shared_ptr<const RegisteredModel> model = registered(readFile(path, "model"), path);
        if (!model->applicability)
            throw Error("model '" + path +
                        "' has no applicability record (run `ompl_portfolio calibrate`), so "
                        "it cannot be chosen by the kind of scene it fits");
        const std::lock_guard<std::mutex> lock(state_->mutex);
        state_->models.insert(state_->models.begin(), std::move(model));
    }

    std::vector<RegisteredModel> ModelRegistry::models() const
    {
        const std::lock_guard<std::mutex> lock(state_->mutex);
        std::vector<RegisteredModel> copy;
        for (const auto &model : state_->models)
            copy.push_back(*model);
        return copy;
    }

    std::shared_ptr<const RegisteredModel> ModelRegistry::find(const std::string &kind,
                                                               const std::string &space) const
    {
        const std::lock_guard<std::mutex> lock(state_->mutex);
        for (const auto &model : state_->models)
            if (model->applicability && model->applicability->stateSpace == space && fitsKind(*model, kind))
                return model;
        return nullptr;
    }

    std::shared_ptr<const RegisteredModel> ModelRegistry::forSpace(const std::string &space) const
    {
        const std::lock_guard<std::mutex> lock(state_->mutex);
        for (const auto &model : state_->models)
            if (model->applicability && model->applicability->stateSpace == space)
                return model;
        return state_->models.back(); // the compiled-in model, added first
    }

    std::string ModelRegistry::describe() const
    {
        const std::lock_guard<std::mutex> lock(state_->mutex);
        std::string text;
        for (const auto &model : state_->models)
        {
            text += text.empty() ? "" : "; ";
            text += model->origin + ": ";
            if (!model->applicability)
            {
                text += "no applicability record";
                continue;
            }
            std::string kinds;
            for (const std::string &kind : model->applicability->sceneKinds)
                kinds += (kinds.empty() ? "" : "+") + kind;
            text += kinds + " in " + model->applicability->stateSpace;
        }
        return text;
    }
} // namespace ompl_portfolio

// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/EnsembleModel.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ModelDocument.h"

#include <nlohmann/json.hpp>

namespace ompl_portfolio
{
    using nlohmann::ordered_json;

    namespace
    {
        /// The members' shared data and split, compared field by field.
        constexpr const char *kSplitFields[] = {"data_fingerprint", "split_seed", "test_fraction",
                                                "validation_fraction"};
    } // namespace

    EnsembleModel EnsembleModel::fromMembers(const std::vector<std::string> &memberTexts,
                                             const std::vector<std::string> &origins)
    {
        if (memberTexts.size() < 2 || memberTexts.size() != origins.size())
            throw Error("an ensemble needs at least two member models");
        std::vector<ModelDocument> members;
        for (std::size_t i = 0; i < memberTexts.size(); ++i)
            members.push_back(parseModelDocument(memberTexts[i], origins[i]));
        return fromMemberDocuments(members);
    }

    EnsembleModel EnsembleModel::fromMemberDocuments(const std::vector<ModelDocument> &members)
    {
        if (members.size() < 2)
            throw Error("an ensemble needs at least two member models");
        EnsembleModel ensemble;
        ordered_json firstTraining;
        const std::string &firstOrigin = members.front().origin;
        for (std::size_t i = 0; i < members.size(); ++i)
        {
            const std::string &origin = members[i].origin;
            std::unique_ptr<RuntimePredictor> member = predictorFromDocument(members[i]);
            if (!member->predictsTime())
                throw Error("model '" + origin + "' is a classifier; an ensemble averages predicted times");
            if (i > 0 && member->planners() != ensemble.members_.front()->planners())
                throw Error("model '" + origin + "' predicts other planners (or another order) than '" +
                            firstOrigin + "'");
            const ordered_json training = members[i].json.value("training", ordered_json());
            if (i == 0)
                firstTraining = training;
            else
                for (const char *field : kSplitFields)
                    if (training.value(field, ordered_json()) != firstTraining.value(field, ordered_json()))
                        throw Error("model '" + origin + "' was trained with another " + field + " than '" +
                                    firstOrigin + "'");
            ensemble.members_.push_back(std::move(member));
            ensemble.memberTexts_.push_back(members[i].json.dump());
        }
        // Readers of the split (evaluate) find it where every model keeps it.
        ordered_json training;
        for (const char *field : kSplitFields)
            training[field] = firstTraining.value(field, ordered_json());
        training["members"] = members.size();
        ensemble.trainingJson_ = training.dump();
        return ensemble;
    }

    std::vector<double> EnsembleModel::predict(const Scene &scene) const
    {
        std::vector<double> mean = members_.front()->predict(scene);
        for (std::size_t m = 1; m < members_.size(); ++m)
        {
            const std::vector<double> scores = members_[m]->predict(scene);
            for (std::size_t p = 0; p < mean.size(); ++p)
                mean[p] += scores[p];
        }
        for (double &value : mean)
            value /= static_cast<double>(members_.size());
        return mean;
    }

    std::string EnsembleModel::toText() const
    {
        ordered_json j;
        j["format"] = kFormat;
        j["kind"] = "ensemble";
        j["task"] = "regress";
        j["planners"] = planners();
        j["training"] = ordered_json::parse(trainingJson_);
        ordered_json members = ordered_json::array();
        for (const std::string &text : memberTexts_)
            members.push_back(ordered_json::parse(text));
        j["members"] = std::move(members);
        return sealedModelText(j);
    }

    EnsembleModel EnsembleModel::fromText(const std::string &text, const std::string &origin)
    {
        return fromDocument(parseModelDocument(text, origin));
    }

    EnsembleModel EnsembleModel::fromDocument(const ModelDocument &document)
    {
        const std::string &origin = document.origin;
        const ModelReader r(origin);
        const ordered_json &j = document.json;
        r.requireKind(j, "ensemble");
        const ordered_json &members = r.at(j, "members");
        if (!members.is_array() || members.size() < 2)
            r.fail("field 'members' must list at least two model documents");
        std::vector<ModelDocument> documents;
        for (std::size_t i = 0; i < members.size(); ++i)
            documents.push_back(checkedModelDocument(members[i], origin + " member " + std::to_string(i)));
        EnsembleModel ensemble = fromMemberDocuments(documents);
        if (r.planners(j) != ensemble.planners())
            r.fail("field 'planners' differs from the members' planners");
        return ensemble;
    }

    EnsembleModel EnsembleModel::load(const std::string &path)
    {
        return fromText(readFile(path, "model"), path);
    }

    void EnsembleModel::save(const std::string &path) const
    {
        writeFileAtomically(path, toText(), "model");
    }
} // namespace ompl_portfolio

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
        EnsembleModel ensemble;
        ordered_json firstTraining;
        for (std::size_t i = 0; i < memberTexts.size(); ++i)
        {
            std::unique_ptr<RuntimePredictor> member = predictorFromText(memberTexts[i], origins[i]);
            if (!member->predictsTime())
                throw Error("model '" + origins[i] + "' is a classifier; an ensemble averages predicted times");
            if (i > 0 && member->planners() != ensemble.members_.front()->planners())
                throw Error("model '" + origins[i] + "' predicts other planners (or another order) than '" +
                            origins[0] + "'");
            const ordered_json training = ordered_json::parse(memberTexts[i]).value("training", ordered_json());
            if (i == 0)
                firstTraining = training;
            else
                for (const char *field : kSplitFields)
                    if (training.value(field, ordered_json()) != firstTraining.value(field, ordered_json()))
                        throw Error("model '" + origins[i] + "' was trained with another " + field + " than '" +
                                    origins[0] + "'");
            ensemble.members_.push_back(std::move(member));
            ensemble.memberTexts_.push_back(memberTexts[i]);
        }
        // Readers of the split (evaluate) find it where every model keeps it.
        ordered_json training;
        for (const char *field : kSplitFields)
            training[field] = firstTraining.value(field, ordered_json());
        training["members"] = memberTexts.size();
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
        j["fnv1a64"] = modelDocumentChecksum(j);
        return j.dump() + "\n";
    }

    EnsembleModel EnsembleModel::fromText(const std::string &text, const std::string &origin)
    {
        const ModelReader r(origin);
        const ordered_json j = r.document(text, kFormat, "ensemble");
        const ordered_json &members = r.at(j, "members");
        if (!members.is_array() || members.size() < 2)
            r.fail("field 'members' must list at least two model documents");
        std::vector<std::string> texts, origins;
        for (std::size_t i = 0; i < members.size(); ++i)
        {
            texts.push_back(members[i].dump());
            origins.push_back(origin + " member " + std::to_string(i));
        }
        EnsembleModel ensemble = fromMembers(texts, origins);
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

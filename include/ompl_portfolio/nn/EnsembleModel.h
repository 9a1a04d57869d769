// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/nn/RuntimePredictor.h"

#include <memory>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    struct ModelDocument; // src/ompl_portfolio/nn/ModelDocument.h

    /// The mean of several regressors' predicted log times (e.g. one configuration trained with
    /// different seeds): averaging cancels part of each member's initialisation- and
    /// shuffling-dependent error, which matters most when times of different problems are
    /// compared (Tables II and III). One file holds the members' complete documents.
    class EnsembleModel : public RuntimePredictor
    {
    public:
        static constexpr const char *kFormat = "ompl_portfolio.model/1";

        /// `memberTexts` are model documents (any kind, regressors only, same planners in the
        /// same order, trained on the same data and split); `origins` name them in errors.
        /// Throws Error naming the member that does not fit.
        static EnsembleModel fromMembers(const std::vector<std::string> &memberTexts,
                                         const std::vector<std::string> &origins);
        static EnsembleModel load(const std::string &path);
        static EnsembleModel fromText(const std::string &text, const std::string &origin);
        /// The same for a document parsed and checked once (loadPredictor(), an ensemble's members).
        static EnsembleModel fromDocument(const ModelDocument &document);
        /// Write atomically (temporary file + rename).
        void save(const std::string &path) const;
        std::string toText() const;

        const std::vector<std::string> &planners() const override { return members_.front()->planners(); }
        bool predictsTime() const override { return true; }
        std::vector<double> predict(const Scene &scene) const override;
        /// The first member's.
        std::string singleBestPlanner() const override { return members_.front()->singleBestPlanner(); }

        std::size_t size() const { return members_.size(); }

    private:
        EnsembleModel() = default;
        static EnsembleModel fromMemberDocuments(const std::vector<ModelDocument> &members);
        std::vector<std::string> memberTexts_;
        std::vector<std::unique_ptr<RuntimePredictor>> members_;
        std::string trainingJson_;
    };
} // namespace ompl_portfolio

// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// The model file's shared document code (private to the library): parsing and checking a file
// once, checksum, checked field access whose errors name the file and field, and the parts every
// model kind writes alike.

#include "ompl_portfolio/core/Hash.h"
#include "ompl_portfolio/nn/PredictionTask.h"
#include "ompl_portfolio/nn/RuntimePredictor.h"

#include <nlohmann/json.hpp>
#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// Checksum of a model document without its "fnv1a64" field (compact dump): any change to a
    /// value, not only to the weights, is detected, so a damaged file never loads as a wrong model.
    inline std::string modelDocumentChecksum(nlohmann::ordered_json document)
    {
        document.erase("fnv1a64");
        return toHex(fnv1a64(document.dump()));
    }

    /// The format every model kind writes (GnnModel::kFormat, FcModel::kFormat, ...).
    inline constexpr const char *kModelFormat = "ompl_portfolio.model/1";

    /// A model file parsed and checked once: a JSON object of kModelFormat whose checksum
    /// matches. Each model kind reads its fields from it (fromDocument), and an ensemble hands
    /// each member its sub-document, so no file and no member is parsed twice.
    struct ModelDocument
    {
        nlohmann::ordered_json json;
        std::string origin; ///< names the file (or member) in errors
    };

    /// Parses `text` and checks it like checkedModelDocument(); errors name `origin`.
    ModelDocument parseModelDocument(const std::string &text, const std::string &origin);
    /// Checks, in order: a JSON object, field `format`, the checksum.
    ModelDocument checkedModelDocument(nlohmann::ordered_json json, const std::string &origin);
    /// The predictor of the document's `kind` (gnn, trees, fc or ensemble): the one place that
    /// knows every kind. Defined in RuntimePredictor.cpp.
    std::unique_ptr<RuntimePredictor> predictorFromDocument(const ModelDocument &document);

    nlohmann::ordered_json vectorToJson(const Eigen::VectorXf &v);

    /// The file text of a finished document: its checksum field set last, one line.
    inline std::string sealedModelText(nlohmann::ordered_json &document)
    {
        document["fnv1a64"] = modelDocumentChecksum(document);
        return document.dump() + "\n";
    }

    /// Floats as base64 (RFC 4648, with padding) of their little-endian IEEE-754 binary32 bytes:
    /// exact and about a third of the size of decimal JSON numbers.
    std::string floatsToBase64(const std::vector<float> &values);

    /// Checked access into a model document; every error is "model 'ORIGIN': what".
    class ModelReader
    {
    public:
        explicit ModelReader(std::string origin) : origin_(std::move(origin)) {}

        [[noreturn]] void fail(const std::string &what) const;

        /// Field `kind` must be `kind`.
        void requireKind(const nlohmann::ordered_json &j, const std::string &kind) const;

        const nlohmann::ordered_json &at(const nlohmann::ordered_json &j, const char *key,
                                         const std::string &path = "") const;
        std::string string(const nlohmann::ordered_json &j, const char *key,
                           const std::string &path = "") const;
        int integer(const nlohmann::ordered_json &j, const char *key, int lo, int hi,
                    const std::string &path = "") const;
        std::vector<int> widths(const nlohmann::ordered_json &v, const std::string &path) const;
        Eigen::VectorXf vector(const nlohmann::ordered_json &j, const char *key, int size, bool positive,
                               const std::string &path) const;
        /// `value` as a float32: a number that is finite and within float32's range (a double such as
        /// 1e300 would become infinity and every prediction NaN); `path` names the field.
        float float32(const nlohmann::ordered_json &value, const std::string &path) const;
        /// Field `planners`: a non-empty array of distinct non-empty names.
        std::vector<std::string> planners(const nlohmann::ordered_json &j) const;
        /// Field `task` (regress / classify).
        PredictionTask task(const nlohmann::ordered_json &j) const;
        /// Field `key` as a JSON object, dumped compactly.
        std::string object(const nlohmann::ordered_json &j, const char *key) const;
        /// Fails unless the dense layers along each chain of widths (inputs, hidden..., outputs) hold
        /// at most 100 million weights: checked before the network is allocated, so a file claiming
        /// 16 layers of 65536 units is an error, not a std::bad_alloc or the OOM killer.
        void requireAffordable(const std::vector<std::vector<int>> &chains) const;
        /// `count` finite floats from base64 text (floatsToBase64's inverse) in field `path`.
        /// Field `parameters.count` of the `parameters` object `p` must equal `expected`.
        void requireParameterCount(const nlohmann::ordered_json &p, std::size_t expected) const;
        std::vector<float> base64Floats(const nlohmann::ordered_json &j, const char *key, std::size_t count,
                                        const std::string &path) const;

    private:
        std::string origin_;
    };

    /// The "sbs" entry of a model's held-out metrics if it names one of its planners, else the
    /// first planner.
    inline std::string singleBestFromMetrics(const std::string &metricsJson,
                                             const std::vector<std::string> &planners)
    {
        const auto metrics = nlohmann::json::parse(metricsJson, nullptr, false);
        if (metrics.is_object() && metrics.contains("sbs") && metrics["sbs"].is_string())
        {
            const std::string name = metrics["sbs"].get<std::string>();
            for (const std::string &planner : planners)
                if (planner == name)
                    return name;
        }
        return planners.front();
    }
} // namespace ompl_portfolio
